#pragma once
// The classification table: what a volume sample of a given HU looks like after windowing,
// the transfer function (or the greyscale ramp) and the colour adjustment, in the paper's
// pipeline order. All of that is a function of HU alone, so it is computed here once per change
// of the visual state and both renderers only interpolate it: the GPU uploads `entries()`, the
// CPU reference calls `sample()`, and the two cannot drift apart.
//
// Entries are premultiplied RGBA for a slab `unitDistanceMm` thick, spaced at most
// kMaxSpacingHu apart over the window [level - width/2, level + width/2], so a feature 1 HU wide
// is still resolved. Outside the window a sample is transparent (compositing) or clamped to the
// window's ends (maximum intensity projection).
#include <glm/glm.hpp>
#include <vector>

#include "model/VisualState.h"

namespace diaphane::reference {

enum class LutPurpose { Compositing, MaximumIntensity };

class ClassificationLut {
 public:
  static constexpr double kMaxSpacingHu = 0.25;
  static constexpr int kDefaultMaxEntries = 16384;

  ClassificationLut(const VisualState& state, LutPurpose purpose,
                    int maxEntries = kDefaultMaxEntries);

  [[nodiscard]] double firstHu() const { return firstHu_; }
  [[nodiscard]] double spacingHu() const { return spacingHu_; }
  [[nodiscard]] double lastHu() const { return firstHu_ + spacingHu_ * (entryCount() - 1); }
  [[nodiscard]] int entryCount() const { return static_cast<int>(entries_.size()); }
  [[nodiscard]] double unitDistanceMm() const { return unitDistanceMm_; }
  [[nodiscard]] LutPurpose purpose() const { return purpose_; }
  [[nodiscard]] const std::vector<glm::vec4>& entries() const { return entries_; }

  // Linear interpolation of the float entries, exactly as the shader does it.
  [[nodiscard]] glm::dvec4 sample(double hu) const;

  // Whether every compositing sample with a HU in [lowHu, highHu] is transparent as the shader
  // interpolates it, allowing one entry either side for its float arithmetic. Always false for
  // maximum intensity, where nothing is skipped.
  [[nodiscard]] bool transparentBetween(double lowHu, double highHu) const;
  // Whether every compositing sample is transparent: the volume adds nothing anywhere.
  [[nodiscard]] bool transparentEverywhere() const;

 private:
  [[nodiscard]] glm::dvec4 classify(double hu, const VisualState& state) const;

  LutPurpose purpose_;
  double firstHu_ = 0.0;
  double spacingHu_ = 1.0;
  double unitDistanceMm_ = 1.0;
  std::vector<glm::vec4> entries_;
  std::vector<int> visibleBefore_;  // entries with alpha > 0 before each index, and in all
};

}  // namespace diaphane::reference
