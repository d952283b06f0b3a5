#pragma once
// An image from the reference renderer: the final colour of each pixel (composited over the
// background, in double) and the number of mesh fragments on its ray. Rows run bottom-up, as in
// OpenGL, so pixel (x, y) is at x + width * y.
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace diaphane::reference {

struct ReferenceImage {
  glm::ivec2 size{0};
  std::vector<glm::dvec3> color;
  std::vector<std::uint32_t> fragmentCounts;
  std::uint32_t maxFragmentCount = 0;
  std::uint64_t totalFragments = 0;

  [[nodiscard]] std::size_t pixelCount() const { return color.size(); }
  // RGBA8 rows top-down (the order of image files), alpha 255.
  [[nodiscard]] std::vector<std::uint8_t> toRgba8TopDown() const;
};

}  // namespace diaphane::reference
