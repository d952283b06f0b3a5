#pragma once
// Turns the raw voxel bytes of a volume file into the int16 values a Volume stores: byte swap,
// optional linear scaling (value = stored * slope + intercept), rounding to the nearest integer
// (halves away from zero) and clamping to the int16 range. NaN becomes 0 and counts as clamped.
#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "io/volume/ScalarType.h"

namespace diaphane {

class Diagnostics;

struct VoxelScaling {
  double slope = 1.0;
  double intercept = 0.0;
  [[nodiscard]] bool identity() const { return slope == 1.0 && intercept == 0.0; }
};

class VoxelConverter {
 public:
  // Gathers dims.x * dims.y * dims.z elements: voxel (i, j, k) is the element at
  // i * strides[0] + j * strides[1] + k * strides[2] (in elements, not bytes) from `bytes`.
  // Throws LoadError(Truncated) naming `file` when an element would lie beyond `byteCount`.
  // `clamped` receives the number of values that did not fit int16.
  static std::vector<std::int16_t> toInt16(const unsigned char* bytes, std::uint64_t byteCount,
                                           ScalarType type, bool swapBytes, glm::ivec3 dims,
                                           std::array<std::uint64_t, 3> strides,
                                           VoxelScaling scaling, const std::string& file,
                                           std::uint64_t& clamped);
  // Adds a ValuesClamped warning when `clamped` > 0.
  static void reportClamped(std::uint64_t clamped, const std::string& file,
                            Diagnostics& diagnostics);
};

}  // namespace diaphane
