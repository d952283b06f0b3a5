#include "model/FrameBudget.h"

#include <array>

namespace diaphane {
namespace {

// From full quality to the cheapest: the step first (it costs the volume march only, which
// dominates), then the resolution (every pass), ending at a quarter of the pixels with a step
// three times as long.
constexpr std::array<FrameBudget::Quality, FrameBudget::kLevels> kQualities{{
    {1.0, 1.0},
    {1.5, 1.0},
    {2.0, 1.0},
    {2.0, 0.75},
    {3.0, 0.75},
    {3.0, 0.5},
}};

}  // namespace

FrameBudget::Quality FrameBudget::quality() const { return kQualities[level_]; }

void FrameBudget::record(double frameMs) {
  if (frameMs > budgetMs_) {
    comfortableFrames_ = 0;
    if (level_ + 1 < kLevels) ++level_;
    return;
  }
  if (frameMs > budgetMs_ * kComfortable) {
    comfortableFrames_ = 0;
    return;
  }
  if (++comfortableFrames_ >= kFramesToClimb && level_ > 0) {
    --level_;
    comfortableFrames_ = 0;
  }
}

}  // namespace diaphane
