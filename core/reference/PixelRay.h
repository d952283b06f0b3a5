#pragma once
// The ray through a pixel centre, as both renderers build it. Pixel (x, y) counts from the
// bottom-left, as in OpenGL. The ray starts on the near plane and `direction` has unit length,
// so the ray parameter t is a distance in millimetres from the near plane: the depth that mesh
// fragments store and the volume march uses. (Window z would lose about a voxel of precision
// at 3 m in float32.)
#include <glm/glm.hpp>

namespace diaphane::reference {

struct PixelRay {
  glm::dvec3 origin{0.0};
  glm::dvec3 direction{0.0, 0.0, -1.0};
  double farT = 0.0;  // where the ray meets the far plane

  [[nodiscard]] glm::dvec3 at(double t) const { return origin + direction * t; }

  // The ray from `origin` along `direction` (normalised here), ending at `farT`.
  [[nodiscard]] static PixelRay along(const glm::dvec3& origin, const glm::dvec3& direction,
                                      double farT);
  // `inverseViewProjection` maps clip space back to patient space.
  [[nodiscard]] static PixelRay through(glm::dvec2 pixelCentre, glm::ivec2 viewport,
                                        const glm::dmat4& inverseViewProjection);
};

}  // namespace diaphane::reference
