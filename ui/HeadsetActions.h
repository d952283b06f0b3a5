#pragma once
// What the headset's controllers asked for in the last frame (HeadsetMirror::takeActions).
#include <optional>

#include "model/RegionOfInterest.h"

namespace diaphane::ui {

struct HeadsetActions {
  std::optional<RegionOfInterest> roi;  // the ROI the hands hold now
  bool roiGrabStarted = false;          // a new grab: a new history entry
  int segmentToHide = -1;  // the segment the pointer hid, or -1 (hidden ones cannot be picked)
  bool undo = false;
};

}  // namespace diaphane::ui
