#include "model/StereoRig.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace diaphane {

EyeView StereoRig::eye(const Camera& camera, Eye eye, double interpupillaryMm, double aspect,
                       const Bounds& scene) {
  const glm::dvec3 towardFocus = camera.focalPoint - camera.position;
  const double focalDistance = glm::length(towardFocus);
  const glm::dvec3 forward = towardFocus / focalDistance;
  const glm::dvec3 right = glm::normalize(glm::cross(forward, camera.viewUp));
  const double side = eye == Eye::Left ? -1.0 : 1.0;
  const glm::dvec3 offset = right * (side * 0.5 * interpupillaryMm);

  EyeView result;
  result.position = camera.position + offset;
  result.view = glm::lookAt(result.position, camera.focalPoint + offset, camera.viewUp);
  // The mono frustum at the near plane, shifted toward the other eye by the eye's offset scaled
  // from the focal plane to the near plane: both frusta then cover the same focal-plane window.
  const glm::dvec2 planes = camera.clipPlanes(scene);
  const double top = planes.x * std::tan(glm::radians(camera.viewAngleDegrees) * 0.5);
  const double halfWidth = top * aspect;
  const double shift = -side * 0.5 * interpupillaryMm * planes.x / focalDistance;
  result.projection =
      glm::frustum(-halfWidth + shift, halfWidth + shift, -top, top, planes.x, planes.y);
  return result;
}

}  // namespace diaphane
