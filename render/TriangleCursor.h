#pragma once
// Walks the triangles of a list of segments in pieces: where a pass that draws them piece by
// piece has got to (the segment of the list and the triangle within it), and the drawing of the
// next piece from there.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace diaphane::render {

class GpuScene;
struct RenderFrame;

class TriangleCursor {
 public:
  // `segments` (indices into the scene's) must stay the same while this cursor walks them.
  TriangleCursor() = default;

  void restart() { segment_ = 0, firstTriangle_ = 0; }
  [[nodiscard]] bool atEnd(const std::vector<std::size_t>& segments) const {
    return segment_ >= segments.size();
  }
  // The triangles from here to the end, each segment at its level of `frame`.
  [[nodiscard]] std::uint64_t left(const GpuScene& scene, const RenderFrame& frame,
                                   const std::vector<std::size_t>& segments) const;
  // Draws up to `triangles` from here on (the scene's vertex array bound), each segment at its
  // level of `frame`, calling `beforeSegment(segment)` before drawing each segment's part;
  // returns the triangles drawn.
  std::uint64_t draw(const GpuScene& scene, const RenderFrame& frame,
                     const std::vector<std::size_t>& segments, std::uint64_t triangles,
                     const std::function<void(std::size_t)>& beforeSegment);

 private:
  std::size_t segment_ = 0;          // into the list of segments
  std::uint64_t firstTriangle_ = 0;  // within that segment
};

}  // namespace diaphane::render
