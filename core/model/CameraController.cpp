#include "model/CameraController.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace diaphane {
namespace {

// Below this sine of the angle between the view direction and the view-up there is no stable
// right axis (the same bound the case file holds a camera to).
constexpr double kMinUpSine = 1e-6;

struct ViewAxes {
  glm::dvec3 right;
  glm::dvec3 up;
};

// A unit vector across `axis` (not zero): from the patient axis least along it.
glm::dvec3 perpendicularTo(const glm::dvec3& axis) {
  const glm::dvec3 size = glm::abs(axis);
  const glm::dvec3 other = size.x <= size.y && size.x <= size.z ? glm::dvec3(1.0, 0.0, 0.0)
                           : size.y <= size.z                   ? glm::dvec3(0.0, 1.0, 0.0)
                                                                : glm::dvec3(0.0, 0.0, 1.0);
  return glm::normalize(glm::cross(axis, other));
}

// The axes the moves turn about and slide along: the camera's own view-up, and the right axis
// across it and the view direction. Without a right axis, one across the view direction stands
// in, and the up is made square to both, so that a move leaves a camera lookAt can use.
ViewAxes axesOf(const glm::dvec3& offset, const glm::dvec3& viewUp) {
  const glm::dvec3 up = glm::normalize(viewUp);
  const glm::dvec3 across = glm::cross(-offset, up);
  if (glm::length(across) > kMinUpSine * glm::length(offset)) return {glm::normalize(across), up};
  if (offset == glm::dvec3(0.0)) return {perpendicularTo(up), up};
  const glm::dvec3 right = perpendicularTo(offset);
  return {right, glm::normalize(glm::cross(right, -offset))};
}

}  // namespace

Camera CameraController::orbit(const Camera& camera, glm::dvec2 pixels) {
  const glm::dvec3 offset = camera.position - camera.focalPoint;
  const ViewAxes axes = axesOf(offset, camera.viewUp);
  glm::dmat4 rotation =
      glm::rotate(glm::dmat4(1.0), glm::radians(-pixels.x * kDegreesPerPixel), axes.up);
  rotation = glm::rotate(rotation, glm::radians(-pixels.y * kDegreesPerPixel), axes.right);
  Camera turned = camera;
  turned.position = camera.focalPoint + glm::dvec3(rotation * glm::dvec4(offset, 0.0));
  turned.viewUp = glm::normalize(glm::dvec3(rotation * glm::dvec4(axes.up, 0.0)));
  return turned;
}

Camera CameraController::pan(const Camera& camera, glm::dvec2 pixels, int viewportHeight) {
  const glm::dvec3 offset = camera.position - camera.focalPoint;
  const double distance = glm::length(offset);
  const double millimetresPerPixel = 2.0 * distance *
                                     std::tan(glm::radians(camera.viewAngleDegrees) / 2.0) /
                                     std::max(1, viewportHeight);
  const ViewAxes axes = axesOf(offset, camera.viewUp);
  // The screen's up, square to the view: a view-up tilted towards the view direction would move
  // the eye along its line of sight too.
  const glm::dvec3 square = glm::cross(axes.right, -offset);
  const glm::dvec3 screenUp = glm::length(square) > 0.0 ? glm::normalize(square) : axes.up;
  const glm::dvec3 shift = (-pixels.x * axes.right + pixels.y * screenUp) * millimetresPerPixel;
  Camera moved = camera;
  moved.position += shift;
  moved.focalPoint += shift;
  return moved;
}

Camera CameraController::zoom(const Camera& camera, double steps) {
  const glm::dvec3 offset = camera.position - camera.focalPoint;
  const double distance = glm::length(offset);
  // An eye on the focal point has no line to move along.
  if (!(distance > 0.0 && std::isfinite(distance)) || std::isnan(steps)) return camera;
  double factor = std::pow(kZoomPerStep, steps);
  const double wanted = distance * factor;
  if (!(wanted >= kMinDistanceMm && wanted <= kMaxDistanceMm)) {
    factor = std::clamp(wanted, kMinDistanceMm, kMaxDistanceMm) / distance;
  }
  Camera zoomed = camera;
  zoomed.position = camera.focalPoint + offset * factor;
  return zoomed;
}

}  // namespace diaphane
