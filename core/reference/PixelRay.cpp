#include "reference/PixelRay.h"

namespace diaphane::reference {

PixelRay PixelRay::through(glm::dvec2 pixelCentre, glm::ivec2 viewport,
                           const glm::dmat4& inverseViewProjection) {
  const glm::dvec2 ndc = pixelCentre / glm::dvec2(viewport) * 2.0 - 1.0;
  const glm::dvec4 nearPoint = inverseViewProjection * glm::dvec4(ndc, -1.0, 1.0);
  const glm::dvec4 farPoint = inverseViewProjection * glm::dvec4(ndc, 1.0, 1.0);
  PixelRay ray;
  ray.origin = glm::dvec3(nearPoint) / nearPoint.w;
  const glm::dvec3 toFar = glm::dvec3(farPoint) / farPoint.w - ray.origin;
  ray.farT = glm::length(toFar);
  ray.direction = toFar / ray.farT;
  return ray;
}

PixelRay PixelRay::along(const glm::dvec3& origin, const glm::dvec3& direction, double farT) {
  PixelRay ray;
  ray.origin = origin;
  ray.direction = glm::normalize(direction);
  ray.farT = farT;
  return ray;
}

}  // namespace diaphane::reference
