#pragma once
// A pose of the headset's tracking space (OpenXR's XrPosef, without its headers): metres, with
// +y up and -z forward, as OpenXR defines its reference spaces.
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace diaphane {

struct HeadsetPose {
  glm::dquat orientation{1.0, 0.0, 0.0, 0.0};
  glm::dvec3 positionMetres{0.0};
};

// The four half-angles of an eye's field of view, in radians (OpenXR's XrFovf): left and down
// are negative for a frustum around the forward axis.
struct HeadsetFov {
  double left = -0.7;
  double right = 0.7;
  double up = 0.7;
  double down = -0.7;
};

}  // namespace diaphane
