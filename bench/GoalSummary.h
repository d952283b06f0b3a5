#pragma once
// The goals of issue 5, read off the records per scene and size (reported, never gated):
// - speed at equal or lower error: for each VTK point, the fastest of ours whose RMSE is no
//   higher, and the ratio of the times, repetition by repetition (median and spread);
// - error at equal time: our PSNR minus the paper variant's, interpolated to our frame time
//   (log time) within the paper's measured range;
// - the order of convergence: the least-squares slope of log RMSE against log step, ours and
//   pre-integration's;
// - samples saved by pre-integration: for each pre-integrated point, the samples the midpoint
//   rule (diaphane) needs for the same RMSE, interpolated in log samples against log RMSE
//   between the two midpoint points around it, over the pre-integrated point's samples.
#include <string>
#include <vector>

#include "BenchRecord.h"

namespace diaphane::bench {

class GoalSummary {
 public:
  [[nodiscard]] static std::string markdown(const std::vector<BenchRecord>& records);
};

}  // namespace diaphane::bench
