#include "model/Camera.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <utility>

namespace diaphane {
namespace {

struct NamedView {
  const char* name;
  glm::dvec3 fromCentre;  // where the camera sits, seen from the scene centre (LPS)
  glm::dvec3 up;
};

// LPS: +x is the patient's left, +y posterior, +z superior.
constexpr std::array<NamedView, 6> kNamedViews{{
    {"anterior", {0.0, -1.0, 0.0}, {0.0, 0.0, 1.0}},
    {"posterior", {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}},
    {"left", {1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}},
    {"right", {-1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}},
    {"superior", {0.0, 0.0, 1.0}, {0.0, -1.0, 0.0}},
    {"inferior", {0.0, 0.0, -1.0}, {0.0, -1.0, 0.0}},
}};

double boundingRadius(const Bounds& scene) {
  return scene.empty ? 100.0 : std::max(0.5 * glm::length(scene.max - scene.min), 1.0);
}

glm::dvec3 centreOf(const Bounds& scene) {
  return scene.empty ? glm::dvec3(0.0) : 0.5 * (scene.min + scene.max);
}

}  // namespace

glm::dmat4 Camera::view() const { return glm::lookAt(position, focalPoint, viewUp); }

glm::dvec2 Camera::clipPlanes(const Bounds& scene) const {
  const double radius = boundingRadius(scene);
  const glm::dvec3 forward = glm::normalize(focalPoint - position);
  const double centreDepth = glm::dot(centreOf(scene) - position, forward);
  const double farPlane = std::max(centreDepth + radius * 1.05, 1.0);
  // A near plane closer than needed only costs depth precision for the rasterised meshes; the
  // resolve works in linear depth, so 1/1000 of the far plane is plenty.
  const double nearPlane = std::max(centreDepth - radius * 1.05, farPlane * 1e-3);
  return {nearPlane, farPlane};
}

glm::dmat4 Camera::projection(double aspect, const Bounds& scene) const {
  const glm::dvec2 planes = clipPlanes(scene);
  return glm::perspective(glm::radians(viewAngleDegrees), aspect, planes.x, planes.y);
}

namespace {

// Distance from the box centre at which the box's extent across the view fits the frustum.
double framingDistance(const Bounds& scene, const glm::dvec3& towardCamera, const glm::dvec3& up,
                       double viewAngleDegrees, double aspect) {
  const glm::dvec3 half = scene.empty ? glm::dvec3(100.0) : 0.5 * (scene.max - scene.min);
  const glm::dvec3 right = glm::cross(up, towardCamera);
  const auto extentAlong = [&half](const glm::dvec3& axis) {
    return glm::dot(half, glm::abs(axis));
  };
  const double tangent = std::tan(glm::radians(viewAngleDegrees) * 0.5);
  const double fitHeight = extentAlong(up) / tangent;
  const double fitWidth = extentAlong(right) / (tangent * std::max(aspect, 1e-3));
  return std::max({fitHeight, fitWidth, 1.0}) * 1.05 + extentAlong(towardCamera);
}

}  // namespace

std::optional<Camera> Camera::named(const std::string& name, const Bounds& scene, double aspect) {
  for (const NamedView& view : kNamedViews) {
    if (name != view.name) continue;
    Camera camera;
    const double distance =
        framingDistance(scene, view.fromCentre, view.up, camera.viewAngleDegrees, aspect);
    camera.focalPoint = centreOf(scene);
    camera.position = camera.focalPoint + view.fromCentre * distance;
    camera.viewUp = view.up;
    return camera;
  }
  return std::nullopt;
}

}  // namespace diaphane
