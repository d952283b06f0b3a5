#pragma once
// The positions a slice plane can take across a volume along its normal: from the first to the
// last voxel centre, in steps of one voxel (SliceReformatter::sliceStep). Index 0 is `first`.
#include <algorithm>
#include <cmath>

namespace diaphane {

struct SliceRange {
  double first = 0.0;  // plane position (dot(normal, p)) in mm
  double last = 0.0;
  double step = 1.0;  // mm, > 0
  int count = 0;      // 0 when there is nothing to slice

  // Nearest slice index of a plane position, clamped to the range.
  [[nodiscard]] int indexOf(double position) const {
    if (count <= 0) return 0;
    const double index = std::round((position - first) / step);
    return static_cast<int>(std::clamp(index, 0.0, static_cast<double>(count - 1)));
  }
  [[nodiscard]] double positionOf(int index) const { return first + step * index; }
  [[nodiscard]] double clamp(double position) const {
    return std::clamp(position, std::min(first, last), std::max(first, last));
  }
};

}  // namespace diaphane
