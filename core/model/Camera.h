#pragma once
// A perspective camera in patient LPS millimetres. The renderers take plain view and projection
// matrices, so any camera (or each eye of a stereo pair) can drive them; this class makes those
// matrices for the usual named views of a case.
#include <glm/glm.hpp>
#include <optional>
#include <string>

#include "model/Mesh.h"

namespace diaphane {

struct Camera {
  glm::dvec3 position{0.0, -500.0, 0.0};
  glm::dvec3 focalPoint{0.0};
  glm::dvec3 viewUp{0.0, 0.0, 1.0};
  double viewAngleDegrees = 30.0;  // vertical field of view
  bool operator==(const Camera&) const = default;

  [[nodiscard]] glm::dmat4 view() const;
  // Near and far planes are fitted around `scene` so that depth precision is not wasted.
  [[nodiscard]] glm::dmat4 projection(double aspect, const Bounds& scene) const;
  // The near and far distances projection() uses.
  [[nodiscard]] glm::dvec2 clipPlanes(const Bounds& scene) const;

  // A camera looking at the centre of `scene` from a patient direction ("anterior",
  // "posterior", "left", "right", "superior", "inferior"), just far enough to frame the scene's
  // box in a viewport of `aspect` (width / height). Empty when the name is unknown.
  [[nodiscard]] static std::optional<Camera> named(const std::string& name, const Bounds& scene,
                                                   double aspect = 1.0);
};

}  // namespace diaphane
