#pragma once
// Chooses the quality of each frame of the 3D view from what earlier frames cost: while the
// user drags a slider or the camera, the best quality whose predicted time fits the frame
// budget; once the user stops, better and better frames up to full quality. Predictions come
// from measured frames only: before any is measured, the cheapest quality is chosen.
//
// The model: a frame's time is its mesh pass (when the fragment lists must be built: the camera
// or the drawn segments changed) plus its resolve, plus what showing it and the inputs around
// it cost the GUI thread. The resolve costs a measured amount per
// pixel for each step factor (another factor's rate, scaled by the step, until this one is
// measured). The mesh pass is bound by triangles more than by pixels: it is interpolated
// between the sizes measured (the square root of the pixel ratio from a single size).
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "model/FrameQuality.h"

namespace diaphane {

class ProgressiveQuality {
 public:
  static constexpr double kDefaultBudgetMs = 100.0;
  // Interactive frames aim at this share of the budget: a new input waits for the frame in
  // progress to end before its own frame starts.
  static constexpr double kTargetShare = 0.75;
  static constexpr double kSwitchShare = 0.6;
  // A refinement step is the cheapest quality predicted to cost at least this many times the
  // frame shown (or full quality), so that refining costs a third more than full quality alone.
  static constexpr double kRefinementRatio = 4.0;

  explicit ProgressiveQuality(double budgetMs = kDefaultBudgetMs) : budgetMs_(budgetMs) {}
  void setBudget(double budgetMs) { budgetMs_ = budgetMs; }
  [[nodiscard]] double budgetMs() const { return budgetMs_; }

  // The qualities on offer, from full to the cheapest.
  [[nodiscard]] static const std::vector<FrameQuality>& ladder();

  // A frame of `quality` with `pixels` took `meshMs` in its mesh pass (when it ran one) and
  // `resolveMs` in its resolve.
  void record(const FrameQuality& quality, std::uint64_t pixels, std::optional<double> meshMs,
              double resolveMs);
  // What a frame costs beyond its passes, from one interactive frame to the next: showing the
  // frame before it (the window composes the 3D view on each repaint) and the inputs handled
  // between its slices. `frameMs` is the wall time from the frame's start to its end, `workMs`
  // the time its passes took.
  void recordOverhead(double frameMs, double workMs);
  // What a frame of `quality` of a view of `viewPixels` would take, its overhead included;
  // nothing before it can be told from measurements.
  [[nodiscard]] std::optional<double> predictMs(const FrameQuality& quality,
                                                std::uint64_t viewPixels, bool meshPass) const;
  // The best quality predicted within the budget's target; the cheapest when none is, or
  // nothing is measured yet. `meshPass`: the lists must be built whatever the size (the camera
  // or the segments changed); otherwise only a size other than `listPixels`, the size the last
  // lists were built at, needs them.
  // While an interaction goes on (`current`: the quality of its last frame), a better quality
  // is taken only when it fits with room to spare (kSwitchShare), and a worse one only when the
  // current one no longer fits: a quality that flips between two sizes builds the lists anew
  // each time.
  [[nodiscard]] FrameQuality interactive(std::uint64_t viewPixels, bool meshPass,
                                         std::uint64_t listPixels = 0,
                                         std::optional<FrameQuality> current = std::nullopt) const;
  // The next frame after `shown` on the way to full quality.
  [[nodiscard]] FrameQuality refinement(const FrameQuality& shown, std::uint64_t viewPixels) const;

  [[nodiscard]] static std::uint64_t pixelsAt(const FrameQuality& quality,
                                              std::uint64_t viewPixels);

 private:
  [[nodiscard]] std::optional<double> resolveMsPerPixel(double stepFactor) const;
  [[nodiscard]] std::optional<double> meshMs(std::uint64_t pixels) const;

  double budgetMs_;
  std::map<double, double> resolveMsPerPixel_;      // by step factor
  std::map<std::uint64_t, double> meshMsByPixels_;  // the newest measurement of each size
  double overheadMs_ = 0.0;
};

}  // namespace diaphane
