#pragma once
// The volume was too large for the GPU (its 3D texture limit on some axis, or the renderer's
// volume budget) and is shown resampled on the CPU (core/geometry/VolumeDownsampler): the same
// patient box with fewer, larger voxels. The ui warns while it applies.
#include <glm/glm.hpp>

namespace diaphane::render {

struct VolumeResampling {
  glm::ivec3 original{0};
  glm::ivec3 shown{0};
  bool operator==(const VolumeResampling&) const = default;
};

}  // namespace diaphane::render
