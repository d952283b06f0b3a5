#include "xr/XrControllerInput.h"

#include <cstring>
#include <string>
#include <vector>

#include "xr/XrFailure.h"
#include "xr/XrPoseConversion.h"
#include "xr/XrStruct.h"

namespace diaphane::xr {
namespace {

struct Binding {
  const char* action;  // "grab", "select", "undo", "grip", "aim"
  const char* path;
};

struct Profile {
  const char* name;
  std::vector<Binding> bindings;
};

// Valid paths only: a runtime refuses a profile's whole suggestion for one path it lacks.
const std::vector<Profile>& profiles() {
  static const std::vector<Profile> all{
      {"/interaction_profiles/khr/simple_controller",
       {{"select", "/user/hand/left/input/select/click"},
        {"select", "/user/hand/right/input/select/click"},
        {"undo", "/user/hand/left/input/menu/click"},
        {"undo", "/user/hand/right/input/menu/click"},
        {"grip", "/user/hand/left/input/grip/pose"},
        {"grip", "/user/hand/right/input/grip/pose"},
        {"aim", "/user/hand/left/input/aim/pose"},
        {"aim", "/user/hand/right/input/aim/pose"}}},
      {"/interaction_profiles/oculus/touch_controller",
       {{"grab", "/user/hand/left/input/squeeze/value"},
        {"grab", "/user/hand/right/input/squeeze/value"},
        {"select", "/user/hand/left/input/trigger/value"},
        {"select", "/user/hand/right/input/trigger/value"},
        {"undo", "/user/hand/left/input/y/click"},
        {"undo", "/user/hand/right/input/b/click"},
        {"grip", "/user/hand/left/input/grip/pose"},
        {"grip", "/user/hand/right/input/grip/pose"},
        {"aim", "/user/hand/left/input/aim/pose"},
        {"aim", "/user/hand/right/input/aim/pose"}}},
      {"/interaction_profiles/valve/index_controller",
       {{"grab", "/user/hand/left/input/squeeze/value"},
        {"grab", "/user/hand/right/input/squeeze/value"},
        {"select", "/user/hand/left/input/trigger/click"},
        {"select", "/user/hand/right/input/trigger/click"},
        {"undo", "/user/hand/left/input/b/click"},
        {"undo", "/user/hand/right/input/b/click"},
        {"grip", "/user/hand/left/input/grip/pose"},
        {"grip", "/user/hand/right/input/grip/pose"},
        {"aim", "/user/hand/left/input/aim/pose"},
        {"aim", "/user/hand/right/input/aim/pose"}}},
      {"/interaction_profiles/htc/vive_controller",
       {{"grab", "/user/hand/left/input/squeeze/click"},
        {"grab", "/user/hand/right/input/squeeze/click"},
        {"select", "/user/hand/left/input/trigger/click"},
        {"select", "/user/hand/right/input/trigger/click"},
        {"undo", "/user/hand/left/input/menu/click"},
        {"undo", "/user/hand/right/input/menu/click"},
        {"grip", "/user/hand/left/input/grip/pose"},
        {"grip", "/user/hand/right/input/grip/pose"},
        {"aim", "/user/hand/left/input/aim/pose"},
        {"aim", "/user/hand/right/input/aim/pose"}}},
  };
  return all;
}

}  // namespace

XrControllerInput::XrControllerInput(XrInstance instance, XrSession session)
    : instance_(instance), session_(session) {
  handPaths_ = {path("/user/hand/left"), path("/user/hand/right")};
  auto info = xrStruct<XrActionSetCreateInfo>(XR_TYPE_ACTION_SET_CREATE_INFO);
  std::strncpy(info.actionSetName, "diaphane", XR_MAX_ACTION_SET_NAME_SIZE - 1);
  std::strncpy(info.localizedActionSetName, "Diaphane", XR_MAX_LOCALIZED_ACTION_SET_NAME_SIZE - 1);
  XrFailure::check(xrCreateActionSet(instance_, &info, &set_), "xrCreateActionSet");
  createActions();
  suggestBindings();
  auto attach = xrStruct<XrSessionActionSetsAttachInfo>(XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO);
  attach.countActionSets = 1;
  attach.actionSets = &set_;
  XrFailure::check(xrAttachSessionActionSets(session_, &attach), "xrAttachSessionActionSets");
  createSpaces();
}

XrControllerInput::~XrControllerInput() {
  for (XrSpace space : gripSpaces_) {
    if (space != XR_NULL_HANDLE) xrDestroySpace(space);
  }
  for (XrSpace space : aimSpaces_) {
    if (space != XR_NULL_HANDLE) xrDestroySpace(space);
  }
  // Destroying the set destroys its actions.
  if (set_ != XR_NULL_HANDLE) xrDestroyActionSet(set_);
}

XrPath XrControllerInput::path(const char* text) const {
  XrPath result = XR_NULL_PATH;
  XrFailure::check(xrStringToPath(instance_, text, &result), "xrStringToPath");
  return result;
}

void XrControllerInput::createActions() {
  const auto make = [this](const char* name, const char* label, XrActionType type,
                           XrAction& action) {
    auto info = xrStruct<XrActionCreateInfo>(XR_TYPE_ACTION_CREATE_INFO);
    std::strncpy(info.actionName, name, XR_MAX_ACTION_NAME_SIZE - 1);
    std::strncpy(info.localizedActionName, label, XR_MAX_LOCALIZED_ACTION_NAME_SIZE - 1);
    info.actionType = type;
    info.countSubactionPaths = 2;
    info.subactionPaths = handPaths_.data();
    XrFailure::check(xrCreateAction(set_, &info, &action), "xrCreateAction");
  };
  make("grab", "Move and resize the ROI", XR_ACTION_TYPE_BOOLEAN_INPUT, grab_);
  make("select", "Show or hide a segment", XR_ACTION_TYPE_BOOLEAN_INPUT, select_);
  make("undo", "Undo", XR_ACTION_TYPE_BOOLEAN_INPUT, undo_);
  make("grip", "Hand", XR_ACTION_TYPE_POSE_INPUT, gripPose_);
  make("aim", "Pointer", XR_ACTION_TYPE_POSE_INPUT, aimPose_);
}

// A profile the runtime does not know is skipped: the others still bind.
void XrControllerInput::suggestBindings() {
  const auto actionNamed = [this](const std::string& name) {
    if (name == "grab") return grab_;
    if (name == "select") return select_;
    if (name == "undo") return undo_;
    return name == "grip" ? gripPose_ : aimPose_;
  };
  for (const Profile& profile : profiles()) {
    std::vector<XrActionSuggestedBinding> bindings;
    for (const Binding& binding : profile.bindings)
      bindings.push_back({actionNamed(binding.action), path(binding.path)});
    auto suggested = xrStruct<XrInteractionProfileSuggestedBinding>(
        XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING);
    suggested.interactionProfile = path(profile.name);
    suggested.countSuggestedBindings = static_cast<std::uint32_t>(bindings.size());
    suggested.suggestedBindings = bindings.data();
    (void)xrSuggestInteractionProfileBindings(instance_, &suggested);
  }
}

void XrControllerInput::createSpaces() {
  for (std::size_t hand = 0; hand < 2; ++hand) {
    auto info = xrStruct<XrActionSpaceCreateInfo>(XR_TYPE_ACTION_SPACE_CREATE_INFO);
    info.subactionPath = handPaths_[hand];
    info.poseInActionSpace.orientation.w = 1.0F;
    info.action = gripPose_;
    XrFailure::check(xrCreateActionSpace(session_, &info, &gripSpaces_[hand]),
                     "xrCreateActionSpace(grip)");
    info.action = aimPose_;
    XrFailure::check(xrCreateActionSpace(session_, &info, &aimSpaces_[hand]),
                     "xrCreateActionSpace(aim)");
  }
}

bool XrControllerInput::pressed(XrAction action, std::size_t hand) const {
  auto info = xrStruct<XrActionStateGetInfo>(XR_TYPE_ACTION_STATE_GET_INFO);
  info.action = action;
  info.subactionPath = handPaths_[hand];
  auto state = xrStruct<XrActionStateBoolean>(XR_TYPE_ACTION_STATE_BOOLEAN);
  XrFailure::check(xrGetActionStateBoolean(session_, &info, &state), "xrGetActionStateBoolean");
  return state.isActive == XR_TRUE && state.currentState == XR_TRUE;
}

bool XrControllerInput::locate(XrSpace space, XrSpace room, XrTime time, HeadsetPose& pose) const {
  auto location = xrStruct<XrSpaceLocation>(XR_TYPE_SPACE_LOCATION);
  XrFailure::check(xrLocateSpace(space, room, time, &location), "xrLocateSpace(hand)");
  const XrSpaceLocationFlags needed =
      XR_SPACE_LOCATION_POSITION_VALID_BIT | XR_SPACE_LOCATION_ORIENTATION_VALID_BIT;
  if ((location.locationFlags & needed) != needed) return false;
  pose = toHeadsetPose(location.pose);
  return true;
}

std::array<HeadsetHand, 2> XrControllerInput::read(XrSpace room, XrTime time) {
  std::array<HeadsetHand, 2> hands{};
  const XrActiveActionSet active{set_, XR_NULL_PATH};
  auto sync = xrStruct<XrActionsSyncInfo>(XR_TYPE_ACTIONS_SYNC_INFO);
  sync.countActiveActionSets = 1;
  sync.activeActionSets = &active;
  const XrResult synced = xrSyncActions(session_, &sync);
  if (synced == XR_SESSION_NOT_FOCUSED) return hands;  // another application has the input
  XrFailure::check(synced, "xrSyncActions");
  for (std::size_t hand = 0; hand < 2; ++hand) {
    HeadsetHand& read = hands[hand];
    read.tracked = locate(gripSpaces_[hand], room, time, read.grip) &&
                   locate(aimSpaces_[hand], room, time, read.aim);
    read.grab = pressed(grab_, hand);
    read.select = pressed(select_, hand);
    read.undo = pressed(undo_, hand);
  }
  return hands;
}

}  // namespace diaphane::xr
