#pragma once
// Where the head and the two eyes are for one headset frame, as the runtime located them.
#include <array>

#include "model/HeadsetPose.h"

namespace diaphane::xr {

struct HeadsetFrame {
  HeadsetPose head;
  std::array<HeadsetPose, 2> eyes;  // left, right
  std::array<HeadsetFov, 2> fovs;
};

}  // namespace diaphane::xr
