#pragma once
// An axis-aligned rectangle in a slice plane's 2D coordinates (millimetres along the plane's
// screen right and down vectors).
#include <glm/glm.hpp>

namespace diaphane {

struct PlaneRect {
  glm::dvec2 min{0.0};
  glm::dvec2 max{0.0};

  [[nodiscard]] double width() const { return max.x - min.x; }
  [[nodiscard]] double height() const { return max.y - min.y; }
  [[nodiscard]] glm::dvec2 center() const { return (min + max) * 0.5; }
  [[nodiscard]] bool empty() const { return !(max.x > min.x && max.y > min.y); }
};

}  // namespace diaphane
