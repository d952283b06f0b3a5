#pragma once
// A fixed-size numeric type as the PLY and legacy VTK prechecks read it: its size in bytes,
// whether it is an integer and whether it is signed.
#include <cstddef>

namespace diaphane {

struct PrecheckValueType {
  std::size_t bytes = 0;
  bool integer = false;
  bool isSigned = false;
};

}  // namespace diaphane
