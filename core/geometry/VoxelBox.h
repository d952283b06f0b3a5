#pragma once
// An inclusive box of voxel indices, e.g. the extent of one label in a label map.
#include <glm/glm.hpp>

namespace diaphane {

struct VoxelBox {
  glm::ivec3 min{0};
  glm::ivec3 max{-1};

  [[nodiscard]] bool empty() const { return max.x < min.x || max.y < min.y || max.z < min.z; }
  void extend(const glm::ivec3& voxel) {
    if (empty()) {
      min = max = voxel;
      return;
    }
    min = glm::min(min, voxel);
    max = glm::max(max, voxel);
  }
};

}  // namespace diaphane
