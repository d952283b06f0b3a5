#pragma once
// The box, in index space (voxel centres at integers), that holds every brick able to contribute
// under a classification (BrickValueRange::contributing). A ray's sample outside it lies in a
// brick that classifies as transparent, so the march may leave out in one jump the steps before
// the ray enters the box and after it leaves (docs/rendering.md, "Empty-space skipping"),
// instead of looking up every empty brick on the way.
//
// Brick b covers the positions [b * size, (b + 1) * size), with the positions below 0 in brick 0
// and those past the last voxel in the last brick (the clamp-to-edge sampling), so a box that
// reaches the first or last brick of an axis is open on that side: it ends at the volume's
// bounds, never inside them.
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace diaphane::reference {

class OccupiedBrickBox {
 public:
  // `flags` as BrickValueRange::contributing returns them: brick (i, j, k) at
  // i + bricks.x * (j + bricks.y * k), 1 where it may contribute.
  static OccupiedBrickBox of(const std::vector<std::uint8_t>& flags, glm::ivec3 bricks,
                             int brickSize, glm::ivec3 dimensions);

  // No brick contributes: every sample of every ray is transparent.
  [[nodiscard]] bool empty() const { return empty_; }
  // Index-space bounds; on an axis whose box reaches a volume end, that bound lies past the
  // volume's box (-0.5 or dimensions - 0.5) by at least a brick, so that no sample of the volume
  // is outside on that side.
  [[nodiscard]] glm::dvec3 low() const { return low_; }
  [[nodiscard]] glm::dvec3 high() const { return high_; }

 private:
  bool empty_ = true;
  glm::dvec3 low_{0.0};
  glm::dvec3 high_{0.0};
};

}  // namespace diaphane::reference
