#include "model/ProgressiveQuality.h"

#include <cmath>
#include <iterator>

namespace diaphane {
namespace {

// How much a new measurement moves the per-pixel resolve rate.
constexpr double kNewestWeight = 0.5;
// Mesh pass sizes kept: the newest few are what the view uses now.
constexpr std::size_t kMeshSizesKept = 8;

std::vector<FrameQuality> makeLadder() {
  std::vector<FrameQuality> ladder;
  for (const double scale : {1.0, 2.0 / 3.0, 0.5, 1.0 / 3.0, 0.25, 1.0 / 6.0, 0.125}) {
    ladder.push_back({scale, 1.0});
    ladder.push_back({scale, 2.0});
  }
  return ladder;
}

double interpolate(double x, double x0, double y0, double x1, double y1) {
  return x1 == x0 ? y0 : y0 + (y1 - y0) * (x - x0) / (x1 - x0);
}

}  // namespace

const std::vector<FrameQuality>& ProgressiveQuality::ladder() {
  static const std::vector<FrameQuality> levels = makeLadder();
  return levels;
}

std::uint64_t ProgressiveQuality::pixelsAt(const FrameQuality& quality, std::uint64_t viewPixels) {
  const double pixels = std::round(static_cast<double>(viewPixels) * quality.resolutionScale *
                                   quality.resolutionScale);
  return static_cast<std::uint64_t>(std::max(1.0, pixels));
}

void ProgressiveQuality::record(const FrameQuality& quality, std::uint64_t pixels,
                                std::optional<double> meshMs, double resolveMs) {
  if (pixels == 0) return;
  if (std::isfinite(resolveMs) && resolveMs >= 0.0) {
    const double rate = resolveMs / static_cast<double>(pixels);
    const auto known = resolveMsPerPixel_.find(quality.stepFactor);
    resolveMsPerPixel_[quality.stepFactor] =
        known == resolveMsPerPixel_.end()
            ? rate
            : (1.0 - kNewestWeight) * known->second + kNewestWeight * rate;
  }
  if (meshMs && std::isfinite(*meshMs) && *meshMs >= 0.0) {
    meshMsByPixels_[pixels] = *meshMs;
    if (meshMsByPixels_.size() > kMeshSizesKept) {
      // Keep the sizes nearest the latest one: drop the one farthest from it.
      const auto first = meshMsByPixels_.begin();
      const auto last = std::prev(meshMsByPixels_.end());
      const bool dropFirst = pixels - first->first > last->first - pixels;
      meshMsByPixels_.erase(dropFirst ? first : last);
    }
  }
}

void ProgressiveQuality::recordOverhead(double frameMs, double workMs) {
  if (!std::isfinite(frameMs) || !std::isfinite(workMs) || frameMs < workMs) return;
  overheadMs_ = (1.0 - kNewestWeight) * overheadMs_ + kNewestWeight * (frameMs - workMs);
}

std::optional<double> ProgressiveQuality::resolveMsPerPixel(double stepFactor) const {
  const auto known = resolveMsPerPixel_.find(stepFactor);
  if (known != resolveMsPerPixel_.end()) return known->second;
  if (resolveMsPerPixel_.empty()) return std::nullopt;
  // Another step's rate, scaled: the march costs in proportion to its samples.
  const auto& [factor, rate] = *resolveMsPerPixel_.begin();
  return rate * factor / stepFactor;
}

std::optional<double> ProgressiveQuality::meshMs(std::uint64_t pixels) const {
  if (meshMsByPixels_.empty()) return std::nullopt;
  const auto above = meshMsByPixels_.lower_bound(pixels);
  if (above != meshMsByPixels_.end() && above->first == pixels) return above->second;
  const auto x = static_cast<double>(pixels);
  if (meshMsByPixels_.size() == 1) {
    const auto& [measured, ms] = *meshMsByPixels_.begin();
    return ms * std::sqrt(x / static_cast<double>(measured));
  }
  // Between (or beyond) the two nearest sizes, on a straight line, never below nothing.
  auto low = above == meshMsByPixels_.begin() ? above : std::prev(above);
  auto high = std::next(low);
  if (high == meshMsByPixels_.end()) high = low--;
  const double y = interpolate(x, static_cast<double>(low->first), low->second,
                               static_cast<double>(high->first), high->second);
  return std::max(y, 0.0);
}

std::optional<double> ProgressiveQuality::predictMs(const FrameQuality& quality,
                                                    std::uint64_t viewPixels, bool meshPass) const {
  const std::uint64_t pixels = pixelsAt(quality, viewPixels);
  const std::optional<double> rate = resolveMsPerPixel(quality.stepFactor);
  if (!rate) return std::nullopt;
  double total = overheadMs_ + *rate * static_cast<double>(pixels);
  if (meshPass) {
    const std::optional<double> mesh = meshMs(pixels);
    if (!mesh) return std::nullopt;
    total += *mesh;
  }
  return total;
}

FrameQuality ProgressiveQuality::interactive(std::uint64_t viewPixels, bool meshPass,
                                             std::uint64_t listPixels,
                                             std::optional<FrameQuality> current) const {
  const auto predicted = [&](const FrameQuality& quality) {
    const bool lists = meshPass || pixelsAt(quality, viewPixels) != listPixels;
    return predictMs(quality, viewPixels, lists);
  };
  const auto fits = [&](const FrameQuality& quality, double share) {
    const std::optional<double> ms = predicted(quality);
    return ms && *ms <= share * budgetMs_;
  };
  const bool keepCurrent = current && fits(*current, kTargetShare);
  for (const FrameQuality& quality : ladder()) {
    if (keepCurrent && quality == *current) return quality;
    if (fits(quality, keepCurrent ? kSwitchShare : kTargetShare)) return quality;
  }
  return ladder().back();
}

FrameQuality ProgressiveQuality::refinement(const FrameQuality& shown,
                                            std::uint64_t viewPixels) const {
  const FrameQuality full = ladder().front();
  const std::optional<double> shownMs = predictMs(shown, viewPixels, true);
  if (!shownMs) return full;
  // From the cheapest up: the first that costs enough more than the frame shown.
  for (auto level = ladder().rbegin(); level != ladder().rend(); ++level) {
    const std::optional<double> ms = predictMs(*level, viewPixels, true);
    const bool better =
        level->resolutionScale > shown.resolutionScale ||
        (level->resolutionScale == shown.resolutionScale && level->stepFactor < shown.stepFactor);
    if (better && ms && *ms >= kRefinementRatio * *shownMs) return *level;
  }
  return full;
}

}  // namespace diaphane
