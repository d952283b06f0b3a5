#pragma once
// What the volume texture may take: the largest size on any axis, and bytes in all (0: no
// budget). A volume beyond either is resampled to the largest size within both.
#include <cstdint>

namespace diaphane::render {

struct VolumeTextureLimits {
  int max3dTextureSize = 0;
  std::uint64_t maxBytes = 0;
};

}  // namespace diaphane::render
