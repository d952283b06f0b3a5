#include "render/TriangleCursor.h"

#include <algorithm>

#include "render/GpuScene.h"
#include "render/RenderFrame.h"

namespace diaphane::render {

std::uint64_t TriangleCursor::left(const GpuScene& scene, const RenderFrame& frame,
                                   const std::vector<std::size_t>& segments) const {
  std::uint64_t total = 0;
  for (std::size_t i = segment_; i < segments.size(); ++i)
    total += scene.triangleCount(segments[i], frame.levelOf(segments[i]));
  return total - std::min(total, firstTriangle_);
}

std::uint64_t TriangleCursor::draw(const GpuScene& scene, const RenderFrame& frame,
                                   const std::vector<std::size_t>& segments,
                                   std::uint64_t triangles,
                                   const std::function<void(std::size_t)>& beforeSegment) {
  std::uint64_t drawn = 0;
  while (drawn < triangles && segment_ < segments.size()) {
    const std::size_t segment = segments[segment_];
    const std::size_t level = frame.levelOf(segment);
    const std::uint64_t inSegment = scene.triangleCount(segment, level);
    const std::uint64_t count = std::min(triangles - drawn, inSegment - firstTriangle_);
    if (count > 0) {
      beforeSegment(segment);
      scene.drawTriangles(segment, level, firstTriangle_, count);
    }
    drawn += count;
    firstTriangle_ += count;
    if (firstTriangle_ >= inSegment) {
      ++segment_;
      firstTriangle_ = 0;
    }
  }
  return drawn;
}

}  // namespace diaphane::render
