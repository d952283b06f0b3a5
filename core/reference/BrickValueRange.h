#pragma once
// The value range of a volume per brick, for empty-space skipping. The volume is cut into bricks
// of `brickSize`^3 voxels; a brick's range holds every voxel that a trilinear sample anywhere in
// the brick can read, and one voxel more on each side, so that a sample computed slightly
// outside the brick in float arithmetic is still covered. A brick whose whole range classifies
// as transparent cannot add anything to a ray, and the GL renderer steps over it (see
// docs/rendering.md, "Empty-space skipping").
//
// Brick b along an axis covers the sample positions [b * size, (b + 1) * size) in index space
// (voxel centres at integers), positions below 0 going to brick 0 and those past the last voxel
// to the last brick, as the clamp-to-edge sampling reads them.
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "model/Volume.h"

namespace diaphane::reference {

class ClassificationLut;

class BrickValueRange {
 public:
  static constexpr int kDefaultBrickSize = 8;

  explicit BrickValueRange(const Volume& volume, int brickSize = kDefaultBrickSize);

  [[nodiscard]] int brickSize() const { return brickSize_; }
  [[nodiscard]] glm::ivec3 bricks() const { return bricks_; }
  [[nodiscard]] std::size_t brickCount() const { return minimum_.size(); }
  // Brick (i, j, k) is stored at i + bx * (j + by * k).
  [[nodiscard]] const std::vector<std::int16_t>& minimum() const { return minimum_; }
  [[nodiscard]] const std::vector<std::int16_t>& maximum() const { return maximum_; }

  // 1 for each brick where some sample may be visible under this table, 0 where every sample is
  // transparent. Every brick is 1 for a maximum intensity table, which is never skipped.
  // `marginHu` widens each brick's range: pre-integration reads its table up to one cell beyond
  // the HU of a piece's ends.
  [[nodiscard]] std::vector<std::uint8_t> contributing(const ClassificationLut& table,
                                                       double marginHu = 0.0) const;

 private:
  int brickSize_;
  glm::ivec3 bricks_{0};
  std::vector<std::int16_t> minimum_;
  std::vector<std::int16_t> maximum_;
};

}  // namespace diaphane::reference
