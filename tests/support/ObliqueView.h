#pragma once
// A camera looking obliquely (not along any patient axis, with a tilted up) at an asymmetric
// scene box: the general case for the camera and eye geometry tests (header-only).
#include <glm/glm.hpp>

#include "model/Camera.h"
#include "model/Mesh.h"

namespace diaphane::test {

inline Camera obliqueCamera() {
  Camera camera;
  camera.position = {120.0, -380.0, 90.0};
  camera.focalPoint = {10.0, 20.0, -5.0};
  camera.viewUp = glm::normalize(glm::dvec3(0.1, 0.2, 1.0));
  camera.viewAngleDegrees = 35.0;
  return camera;
}

inline Bounds obliqueScene() { return {{-80.0, -60.0, -70.0}, {90.0, 110.0, 60.0}, false}; }

}  // namespace diaphane::test
