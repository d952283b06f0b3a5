#pragma once
// The speed ratio of a VTK point over one of ours, repetition by repetition: within a
// repetition the frames of both were interleaved (GlFrameTimer), so each repetition's ratio
// shares one stretch of the machine's noise, which the ratio of two separately timed medians
// would not. Reported as the median over the repetitions and their min and max (the spread).
#include <optional>
#include <vector>

#include "BenchRecord.h"
#include "TimingSummary.h"

namespace diaphane::bench {

class PeerRatio {
 public:
  // peer.repetitionMs[r] / ours.repetitionMs[r] over the repetitions both have; none when there
  // is none or a time is not positive.
  [[nodiscard]] static std::optional<TimingSummary> of(const BenchRecord& peer,
                                                       const BenchRecord& ours);
  // Sets ratioVsVtk4 and ratioVsVtk20 of every `diaphane` record from the `vtk-ddp-4` and
  // `vtk-ddp-20` records of the same scene, size and samples.
  static void fillSameStep(std::vector<BenchRecord>& records);
};

}  // namespace diaphane::bench
