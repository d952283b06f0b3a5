#pragma once
// The controllers, through OpenXR actions: one action set with grab (squeeze), select (trigger),
// undo (a face or menu button) and the grip and aim poses of each hand, with bindings suggested
// for the Khronos simple controller, Oculus Touch, Valve Index and HTC Vive controllers (the
// runtime maps them to what is connected; the simple controller has no squeeze, so no grab).
// read() syncs the actions and locates both hands in the session's room space.
#include <openxr/openxr.h>
#include <array>

#include "model/HeadsetHand.h"

namespace diaphane::xr {

class XrControllerInput {
 public:
  // Throws XrFailure. Must be made before the session's first frame (the action set is attached
  // once).
  XrControllerInput(XrInstance instance, XrSession session);
  ~XrControllerInput();
  XrControllerInput(const XrControllerInput&) = delete;
  XrControllerInput& operator=(const XrControllerInput&) = delete;

  // Both hands at `time`, in `room` (left, right); untracked and released while the session is
  // not focused.
  [[nodiscard]] std::array<HeadsetHand, 2> read(XrSpace room, XrTime time);

 private:
  void createActions();
  void suggestBindings();
  void createSpaces();
  [[nodiscard]] bool pressed(XrAction action, std::size_t hand) const;
  [[nodiscard]] bool locate(XrSpace space, XrSpace room, XrTime time, HeadsetPose& pose) const;
  [[nodiscard]] XrPath path(const char* text) const;

  XrInstance instance_;
  XrSession session_;
  XrActionSet set_ = XR_NULL_HANDLE;
  XrAction grab_ = XR_NULL_HANDLE;
  XrAction select_ = XR_NULL_HANDLE;
  XrAction undo_ = XR_NULL_HANDLE;
  XrAction gripPose_ = XR_NULL_HANDLE;
  XrAction aimPose_ = XR_NULL_HANDLE;
  std::array<XrPath, 2> handPaths_{};
  std::array<XrSpace, 2> gripSpaces_{};
  std::array<XrSpace, 2> aimSpaces_{};
};

}  // namespace diaphane::xr
