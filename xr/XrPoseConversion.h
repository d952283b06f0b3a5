#pragma once
// OpenXR's pose and field of view as core's HeadsetPose and HeadsetFov, and back. OpenXR
// stores a quaternion as x, y, z, w; glm's constructor takes w first.
#include <openxr/openxr.h>

#include "model/HeadsetPose.h"

namespace diaphane::xr {

inline HeadsetPose toHeadsetPose(const XrPosef& pose) {
  HeadsetPose result;
  result.orientation =
      glm::dquat(pose.orientation.w, pose.orientation.x, pose.orientation.y, pose.orientation.z);
  result.positionMetres = {pose.position.x, pose.position.y, pose.position.z};
  return result;
}

inline XrPosef toXrPose(const HeadsetPose& pose) {
  XrPosef result{};
  result.orientation = {
      static_cast<float>(pose.orientation.x), static_cast<float>(pose.orientation.y),
      static_cast<float>(pose.orientation.z), static_cast<float>(pose.orientation.w)};
  result.position = {static_cast<float>(pose.positionMetres.x),
                     static_cast<float>(pose.positionMetres.y),
                     static_cast<float>(pose.positionMetres.z)};
  return result;
}

inline HeadsetFov toHeadsetFov(const XrFovf& fov) {
  return {fov.angleLeft, fov.angleRight, fov.angleUp, fov.angleDown};
}

inline XrFovf toXrFov(const HeadsetFov& fov) {
  return {static_cast<float>(fov.left), static_cast<float>(fov.right), static_cast<float>(fov.up),
          static_cast<float>(fov.down)};
}

}  // namespace diaphane::xr
