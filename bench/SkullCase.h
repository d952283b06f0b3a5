#pragma once
// The UI benchmark's heavy case: the Philips head phantom CT (140 slices of 512 x 512) with its
// skull as one opaque surface of about 400 000 triangles, extracted by our own surface
// extraction from the voxels at or above 300 HU and decimated. Built once (about a minute) into
// a folder of its own and reused from there.
#include <string>

namespace diaphane::bench {

class SkullCase {
 public:
  static constexpr int kBoneHu = 300;
  static constexpr double kTargetTriangles = 400000.0;

  // The case file in `folder`, built there from the series first when it is missing. Throws
  // std::runtime_error when the series cannot be read.
  [[nodiscard]] static std::string ensure(const std::string& seriesFolder,
                                          const std::string& folder);
};

}  // namespace diaphane::bench
