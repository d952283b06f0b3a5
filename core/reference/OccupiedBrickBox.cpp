#include "reference/OccupiedBrickBox.h"

#include <algorithm>

namespace diaphane::reference {

OccupiedBrickBox OccupiedBrickBox::of(const std::vector<std::uint8_t>& flags, glm::ivec3 bricks,
                                      int brickSize, glm::ivec3 dimensions) {
  OccupiedBrickBox box;
  glm::ivec3 first(bricks);
  glm::ivec3 last(-1);
  std::size_t index = 0;
  for (int k = 0; k < bricks.z; ++k) {
    for (int j = 0; j < bricks.y; ++j) {
      for (int i = 0; i < bricks.x; ++i, ++index) {
        if (index >= flags.size() || flags[index] == 0) continue;
        first = glm::min(first, glm::ivec3(i, j, k));
        last = glm::max(last, glm::ivec3(i, j, k));
      }
    }
  }
  if (last.x < 0) return box;
  box.empty_ = false;
  // An open side lies a whole brick past the volume's box, so that no rounding of a position
  // just outside the volume makes it "outside" the occupied box.
  const glm::dvec3 size(brickSize);
  for (int axis = 0; axis < 3; ++axis) {
    box.low_[axis] = first[axis] == 0 ? -0.5 - size[axis] : first[axis] * size[axis];
    box.high_[axis] = last[axis] == bricks[axis] - 1 ? dimensions[axis] - 0.5 + size[axis]
                                                     : (last[axis] + 1) * size[axis];
  }
  return box;
}

}  // namespace diaphane::reference
