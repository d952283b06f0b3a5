#include "render/TriangleCursor.h"

#include <algorithm>

#include "render/GpuScene.h"

namespace diaphane::render {

std::uint64_t TriangleCursor::left(const GpuScene& scene,
                                   const std::vector<std::size_t>& segments) const {
  std::uint64_t total = 0;
  for (std::size_t i = segment_; i < segments.size(); ++i)
    total += scene.triangleCount(segments[i]);
  return total - std::min(total, firstTriangle_);
}

std::uint64_t TriangleCursor::draw(const GpuScene& scene, const std::vector<std::size_t>& segments,
                                   std::uint64_t triangles,
                                   const std::function<void(std::size_t)>& beforeSegment) {
  std::uint64_t drawn = 0;
  while (drawn < triangles && segment_ < segments.size()) {
    const std::size_t segment = segments[segment_];
    const std::uint64_t inSegment = scene.triangleCount(segment);
    const std::uint64_t count = std::min(triangles - drawn, inSegment - firstTriangle_);
    if (count > 0) {
      beforeSegment(segment);
      scene.drawTriangles(segment, firstTriangle_, count);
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
