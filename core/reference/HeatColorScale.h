#pragma once
// The colour scale of the depth-complexity map: the number of fragments on a pixel's ray,
// from dark blue (one) through cyan, green and yellow to red (the frame's maximum). Pixels with
// none show the background. The UI draws its legend with `color`. GLSL twin:
// shaders/snippets/heat.glsl.
#include <cstdint>
#include <glm/glm.hpp>

namespace diaphane::reference {

class HeatColorScale {
 public:
  [[nodiscard]] static glm::dvec3 color(std::uint32_t count, std::uint32_t maxCount);
};

}  // namespace diaphane::reference
