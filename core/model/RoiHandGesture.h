#pragma once
// Moves and resizes the ROI with the headset's controllers, as in the paper's Fig. 7. While one
// hand grabs, the ROI follows that hand's motion; while both grab, it follows their midpoint and
// scales with the distance between them. A grab that starts or ends with one hand or two
// re-anchors, so the ROI never jumps. Grabbing a disabled ROI enables it where it was.
#include <array>
#include <optional>

#include "model/HeadsetHand.h"
#include "model/HeadsetScene.h"
#include "model/RegionOfInterest.h"

namespace diaphane {

class RoiHandGesture {
 public:
  static constexpr double kMinHalfSizeMm = 1.0;
  static constexpr double kMaxHalfSizeMm = 2000.0;

  // The ROI for this frame while a hand grabs; empty when none does.
  std::optional<RegionOfInterest> update(const HeadsetScene& scene,
                                         const std::array<HeadsetHand, 2>& hands,
                                         const RegionOfInterest& current);
  [[nodiscard]] bool active() const { return start_.has_value(); }

 private:
  struct Start {
    RegionOfInterest roi;
    glm::dvec3 anchor{0.0};  // patient mm: the grabbing hand, or the midpoint of both
    double span = 0.0;       // mm between the hands when both grab
    int hands = 0;
  };
  std::optional<Start> start_;
};

}  // namespace diaphane
