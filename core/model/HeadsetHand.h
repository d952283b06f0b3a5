#pragma once
// One hand's controller in a headset frame: where it is (the grip, and the aim of its pointer,
// which points along the pose's -z), and the buttons Diaphane binds (xr/XrControllerInput).
#include "model/HeadsetPose.h"

namespace diaphane {

struct HeadsetHand {
  bool tracked = false;  // the poses below are valid
  HeadsetPose grip;
  HeadsetPose aim;
  bool grab = false;    // squeeze held: moves the ROI (both hands: resizes it)
  bool select = false;  // trigger held: a press toggles the segment the pointer is on
  bool undo = false;    // the undo button held: a press undoes the last edit
};

}  // namespace diaphane
