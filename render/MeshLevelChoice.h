#pragma once
// Which mesh level each drawn segment takes this frame (RendererSettings::meshDetailPixels):
// the coarsest whose error, measured in pixels at the segment's nearest distance from the
// camera, stays within the allowed part of a pixel. The nearest distance is that of the
// segment's bounding box, so no part of the surface is drawn coarser than allowed.
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "render/SegmentRange.h"

namespace diaphane::render {

class MeshLevelChoice {
 public:
  // The level by segment index (0 for segments not in `drawn`).
  [[nodiscard]] static std::vector<std::uint8_t> choose(const std::vector<SegmentRange>& segments,
                                                        const std::vector<std::size_t>& drawn,
                                                        const glm::dmat4& view,
                                                        const glm::dmat4& projection,
                                                        glm::ivec2 size, double maxPixels);
  // The side of one pixel (mm) at the nearest point of `bounds`; 0 when the box reaches the
  // camera.
  [[nodiscard]] static double pixelSizeAt(const Bounds& bounds, const glm::dmat4& view,
                                          const glm::dmat4& projection, glm::ivec2 size);
};

}  // namespace diaphane::render
