#include "io/CameraFile.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "io/JsonFields.h"
#include "model/LoadError.h"

namespace diaphane {
namespace {

using jsonfields::fail;
using jsonfields::finiteNumber;
using jsonfields::readIfPresent;
using jsonfields::vector3;
using nlohmann::json;

// Below this sine of the angle between viewUp and the view direction, lookAt has no stable
// "up" to build the view from.
constexpr double kMinUpSine = 1e-6;

// The direction of a finite, non-zero vector, safe from overflow in its length.
glm::dvec3 direction(const glm::dvec3& vector) {
  const double largest = std::max({std::abs(vector.x), std::abs(vector.y), std::abs(vector.z)});
  return glm::normalize(vector / largest);
}

void validate(const Camera& camera, const std::string& where) {
  if (!(camera.viewAngleDegrees > 0.0 && camera.viewAngleDegrees < 180.0)) {
    fail(where + ".viewAngle", "must be between 0 and 180 degrees, both excluded");
  }
  const glm::dvec3 view = camera.focalPoint - camera.position;
  if (view == glm::dvec3(0.0)) fail(where + ".position", "must differ from the focal point");
  if (!std::isfinite(view.x) || !std::isfinite(view.y) || !std::isfinite(view.z)) {
    fail(where + ".position", "is too far from the focal point");
  }
  if (camera.viewUp == glm::dvec3(0.0)) fail(where + ".viewUp", "must not be zero");
  const double sine = glm::length(glm::cross(direction(view), direction(camera.viewUp)));
  if (!(sine > kMinUpSine)) fail(where + ".viewUp", "must not be parallel to the view direction");
}

Camera parse(const json& object, const std::string& where) {
  jsonfields::requireObject(object, where);
  Camera camera;
  readIfPresent(object, "position", where, camera.position, vector3);
  readIfPresent(object, "focalPoint", where, camera.focalPoint, vector3);
  readIfPresent(object, "viewUp", where, camera.viewUp, vector3);
  readIfPresent(object, "viewAngle", where, camera.viewAngleDegrees, finiteNumber);
  validate(camera, where);
  return camera;
}

}  // namespace

Camera CameraFile::read(const std::string& path) {
  const std::string text =
      jsonfields::readBoundedText(path, kMaxFileBytes, DiagnosticCode::Malformed);
  return fromJsonText(text, path);
}

Camera CameraFile::fromJsonText(const std::string& text, const std::string& fileForErrors) {
  json document;
  try {
    document = json::parse(text);
  } catch (const json::exception& error) {
    throw LoadError(
        Diagnostic::of<DiagnosticCode::Malformed>(fileForErrors, {"reason", error.what()}));
  }
  return fromJson(document, fileForErrors);
}

std::string CameraFile::toJsonText(const Camera& camera) { return toJson(camera).dump(2) + "\n"; }

Camera CameraFile::fromJson(const json& object, const std::string& fileForErrors, ReasonCode code,
                            const std::string& where) {
  try {
    return parse(object, where);
  } catch (const jsonfields::FieldError& error) {
    throw LoadError(Diagnostic::withReason(code, fileForErrors, error.what()));
  }
}

json CameraFile::toJson(const Camera& camera) {
  return json{{"position", jsonfields::vector3ToJson(camera.position)},
              {"focalPoint", jsonfields::vector3ToJson(camera.focalPoint)},
              {"viewUp", jsonfields::vector3ToJson(camera.viewUp)},
              {"viewAngle", camera.viewAngleDegrees}};
}

}  // namespace diaphane
