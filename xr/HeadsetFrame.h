#pragma once
// Where the head, the two eyes and the two hands are for one headset frame, as the runtime
// located them.
#include <array>

#include "model/HeadsetHand.h"
#include "model/HeadsetPose.h"

namespace diaphane::xr {

struct HeadsetFrame {
  HeadsetPose head;
  std::array<HeadsetPose, 2> eyes;  // left, right
  std::array<HeadsetFov, 2> fovs;
  std::array<HeadsetHand, 2> hands;  // left, right: the controllers, where present
};

}  // namespace diaphane::xr
