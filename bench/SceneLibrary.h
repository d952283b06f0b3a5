#pragma once
// The benchmark's scenes:
// (a) the demo case: real CT, real organ meshes, the case's own look;
// (b) the Philips 512x512 head phantom series with generated nested translucent spheres, for
//     high depth complexity;
// (c) generated cases the size of the paper's (Case 1: 512x512x661 with about 263 k triangles,
//     Case 2: 512x512x178 with about 411 k);
// (d) the analytic scenes of the render tests (nested spheres in a graded volume, crossing bars,
//     a homogeneous slab).
#include <optional>
#include <string>
#include <vector>

#include "BenchScene.h"

namespace diaphane::bench {

class SceneLibrary {
 public:
  static BenchScene demo(const std::string& casePath);
  // Empty when the shared data is not there.
  static std::optional<BenchScene> philipsNested(const std::string& sharedDataRoot);
  // `number` 1 or 2.
  static BenchScene paperCase(int number);
  static std::vector<BenchScene> analytic();
};

}  // namespace diaphane::bench
