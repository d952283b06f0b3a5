#include "model/RoiHandGesture.h"

#include <algorithm>
#include <vector>

namespace diaphane {

std::optional<RegionOfInterest> RoiHandGesture::update(const HeadsetScene& scene,
                                                       const std::array<HeadsetHand, 2>& hands,
                                                       const RegionOfInterest& current) {
  std::vector<glm::dvec3> grabbing;
  for (const HeadsetHand& hand : hands) {
    if (hand.tracked && hand.grab) grabbing.push_back(scene.patientPosition(hand.grip));
  }
  if (grabbing.empty()) {
    start_.reset();
    return std::nullopt;
  }
  glm::dvec3 anchor(0.0);
  for (const glm::dvec3& point : grabbing) anchor += point;
  anchor /= static_cast<double>(grabbing.size());
  const int count = static_cast<int>(grabbing.size());
  const double span = count == 2 ? glm::distance(grabbing[0], grabbing[1]) : 0.0;
  if (!start_ || start_->hands != count) start_ = Start{current, anchor, span, count};

  RegionOfInterest roi = start_->roi;
  roi.enabled = true;
  roi.center = start_->roi.center + (anchor - start_->anchor);
  if (count == 2 && start_->span > kMinHalfSizeMm) {
    roi.halfSize = glm::clamp(start_->roi.halfSize * (span / start_->span),
                              glm::dvec3(kMinHalfSizeMm), glm::dvec3(kMaxHalfSizeMm));
  }
  return roi;
}

}  // namespace diaphane
