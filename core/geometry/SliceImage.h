#pragma once
// A reformatted slice: float samples (HU) on a square pixel grid in a slice plane's 2D
// coordinates, row-major from the top left. NaN marks a pixel outside the volume.
#include <cstddef>
#include <glm/glm.hpp>
#include <vector>

namespace diaphane {

struct SliceImage {
  int width = 0;
  int height = 0;
  glm::dvec2 origin{0.0};  // plane coordinates of the centre of pixel (0, 0)
  double pixelSize = 1.0;  // mm
  std::vector<float> values;

  [[nodiscard]] bool empty() const { return values.empty(); }
  [[nodiscard]] float at(int x, int y) const {
    return values[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                  static_cast<std::size_t>(x)];
  }
  [[nodiscard]] glm::dvec2 pixelCentre(int x, int y) const {
    return origin + glm::dvec2(x, y) * pixelSize;
  }
};

}  // namespace diaphane
