#include "reference/BrickValueRange.h"

#include <algorithm>
#include <stdexcept>

#include "reference/ClassificationLut.h"

namespace diaphane::reference {
namespace {

struct ValueRange {
  std::int16_t low;
  std::int16_t high;
};

// The voxels along one axis that a brick's samples may read, with one voxel of margin: the
// positions [b * size - 1, (b + 1) * size + 1) read voxels b * size - 1 ... (b + 1) * size + 1.
std::pair<int, int> voxelSpan(int brick, int size, int voxels) {
  return {std::max(brick * size - 1, 0), std::min((brick + 1) * size + 1, voxels - 1)};
}

int brickCount(int voxels, int size) { return std::max(1, (voxels + size - 1) / size); }

// Reduces one axis of a grid of ranges from voxels to bricks. `source(i, j, k)` gives the range
// at a grid point; the output has the same extent on the other axes.
template <typename Source>
std::vector<ValueRange> reduceAxis(glm::ivec3 extent, int axis, int size, Source source,
                                   glm::ivec3& reduced) {
  reduced = extent;
  reduced[axis] = brickCount(extent[axis], size);
  std::vector<ValueRange> out(static_cast<std::size_t>(reduced.x) *
                              static_cast<std::size_t>(reduced.y) *
                              static_cast<std::size_t>(reduced.z));
  glm::ivec3 at{0};
  std::size_t index = 0;
  for (at.z = 0; at.z < reduced.z; ++at.z) {
    for (at.y = 0; at.y < reduced.y; ++at.y) {
      for (at.x = 0; at.x < reduced.x; ++at.x, ++index) {
        const auto [first, last] = voxelSpan(at[axis], size, extent[axis]);
        glm::ivec3 voxel = at;
        ValueRange range{32767, -32768};
        for (voxel[axis] = first; voxel[axis] <= last; ++voxel[axis]) {
          const ValueRange value = source(voxel);
          range.low = std::min(range.low, value.low);
          range.high = std::max(range.high, value.high);
        }
        out[index] = range;
      }
    }
  }
  return out;
}

}  // namespace

BrickValueRange::BrickValueRange(const Volume& volume, int brickSize) : brickSize_(brickSize) {
  if (brickSize < 1) throw std::invalid_argument("brick size must be at least 1");
  const glm::ivec3 dimensions = volume.dimensions();
  if (dimensions.x < 1 || dimensions.y < 1 || dimensions.z < 1) return;
  // One axis at a time, so that each voxel is read about (size + 3) / size times, not cubed.
  const auto voxels = volume.voxels();
  const auto voxelAt = [&](glm::ivec3 v) {
    const std::int16_t value =
        voxels[static_cast<std::size_t>(v.x) +
               static_cast<std::size_t>(dimensions.x) *
                   (static_cast<std::size_t>(v.y) +
                    static_cast<std::size_t>(dimensions.y) * static_cast<std::size_t>(v.z))];
    return ValueRange{value, value};
  };
  glm::ivec3 extentX{0};
  const std::vector<ValueRange> alongX = reduceAxis(dimensions, 0, brickSize, voxelAt, extentX);
  const auto gridAt = [](const std::vector<ValueRange>& grid, glm::ivec3 extent) {
    return [&grid, extent](glm::ivec3 v) {
      return grid[static_cast<std::size_t>(v.x) +
                  static_cast<std::size_t>(extent.x) *
                      (static_cast<std::size_t>(v.y) +
                       static_cast<std::size_t>(extent.y) * static_cast<std::size_t>(v.z))];
    };
  };
  glm::ivec3 extentY{0};
  const std::vector<ValueRange> alongY =
      reduceAxis(extentX, 1, brickSize, gridAt(alongX, extentX), extentY);
  const std::vector<ValueRange> alongZ =
      reduceAxis(extentY, 2, brickSize, gridAt(alongY, extentY), bricks_);
  minimum_.reserve(alongZ.size());
  maximum_.reserve(alongZ.size());
  for (const ValueRange& range : alongZ) {
    minimum_.push_back(range.low);
    maximum_.push_back(range.high);
  }
}

std::vector<std::uint8_t> BrickValueRange::contributing(const ClassificationLut& table,
                                                        double marginHu) const {
  std::vector<std::uint8_t> result(brickCount());
  for (std::size_t i = 0; i < result.size(); ++i) {
    result[i] = table.transparentBetween(minimum_[i] - marginHu, maximum_[i] + marginHu) ? 0 : 1;
  }
  return result;
}

}  // namespace diaphane::reference
