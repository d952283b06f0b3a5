#include "reference/ClassificationLut.h"

#include <algorithm>
#include <cmath>

#include "reference/HsbColor.h"

namespace diaphane::reference {
namespace {

// Piecewise linear between control points, constant beyond the ends; equal HU makes a step.
glm::dvec4 evaluateTransferFunction(const TransferFunction& function, double hu) {
  const auto& points = function.points;
  if (points.empty()) return glm::dvec4(0.0);
  const auto next =
      std::upper_bound(points.begin(), points.end(), hu,
                       [](double value, const auto& point) { return value < point.hu; });
  if (next == points.begin()) return glm::dvec4(points.front().rgba);
  if (next == points.end()) return glm::dvec4(points.back().rgba);
  const auto& before = *(next - 1);
  const double fraction = (hu - before.hu) / (next->hu - before.hu);
  return glm::mix(glm::dvec4(before.rgba), glm::dvec4(next->rgba), fraction);
}

}  // namespace

ClassificationLut::ClassificationLut(const VisualState& state, LutPurpose purpose, int maxEntries)
    : purpose_(purpose), unitDistanceMm_(state.transferFunction.unitDistanceMm) {
  const double width = std::max(state.windowing.width, 1e-3);
  firstHu_ = state.windowing.level - 0.5 * width;
  const int intervals = std::clamp(static_cast<int>(std::ceil(width / kMaxSpacingHu)), 1,
                                   std::max(maxEntries, 2) - 1);
  spacingHu_ = width / intervals;
  entries_.resize(static_cast<std::size_t>(intervals) + 1);
  for (int i = 0; i <= intervals; ++i) {
    entries_[static_cast<std::size_t>(i)] = glm::vec4(classify(firstHu_ + spacingHu_ * i, state));
  }
  visibleBefore_.assign(entries_.size() + 1, 0);
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    visibleBefore_[i + 1] = visibleBefore_[i] + (entries_[i].a > 0.0F ? 1 : 0);
  }
}

glm::dvec4 ClassificationLut::classify(double hu, const VisualState& state) const {
  const double grey = std::clamp((hu - firstHu_) / std::max(state.windowing.width, 1e-3), 0.0, 1.0);
  if (purpose_ == LutPurpose::MaximumIntensity) {
    return {HsbColor::adjust(glm::dvec3(grey), state.colorAdjustment), 1.0};
  }
  glm::dvec4 straight{grey, grey, grey,
                      grey * static_cast<double>(state.transferFunction.greyscaleOpacity)};
  if (state.transferFunction.enabled)
    straight = evaluateTransferFunction(state.transferFunction, hu);
  const glm::dvec3 rgb = HsbColor::adjust(glm::dvec3(straight), state.colorAdjustment);
  const double alpha = std::clamp(straight.a, 0.0, 1.0);
  return {rgb * alpha, alpha};
}

glm::dvec4 ClassificationLut::sample(double hu) const {
  const double position = (hu - firstHu_) / spacingHu_;
  const double last = static_cast<double>(entryCount() - 1);
  if (purpose_ == LutPurpose::Compositing && (position < 0.0 || position > last)) {
    return glm::dvec4(0.0);  // windowing: outside the HU range is transparent
  }
  const double clamped = std::clamp(position, 0.0, last);
  const int lower = std::min(static_cast<int>(clamped), entryCount() - 2);
  const double fraction = clamped - lower;
  const auto at = [this](int i) { return glm::dvec4(entries_[static_cast<std::size_t>(i)]); };
  return glm::mix(at(lower), at(lower + 1), fraction);
}

bool ClassificationLut::transparentBetween(double lowHu, double highHu) const {
  if (purpose_ != LutPurpose::Compositing) return false;
  const double last = static_cast<double>(entryCount() - 1);
  // Outside the table a sample is transparent; inside, it mixes the two entries around it.
  const double from = std::max(0.0, std::floor((lowHu - firstHu_) / spacingHu_) - 1.0);
  const double to = std::min(last, std::ceil((highHu - firstHu_) / spacingHu_) + 1.0);
  if (from > to) return true;
  return visibleBefore_[static_cast<std::size_t>(to) + 1] ==
         visibleBefore_[static_cast<std::size_t>(from)];
}

bool ClassificationLut::transparentEverywhere() const {
  return purpose_ == LutPurpose::Compositing && visibleBefore_.back() == 0;
}

}  // namespace diaphane::reference
