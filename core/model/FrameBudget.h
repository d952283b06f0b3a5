#pragma once
// Keeps each frame within a time budget by lowering its cost before frames are missed: the
// adaptive cost of the interactive desktop view (a coarser ray step, then a lower resolution),
// as levels from full quality to the cheapest. A frame over budget drops one level at once; the
// quality climbs back one level only after a run of frames well under budget, so that it does not
// flicker between two levels. A headset gives each eye its share of the display period.
#include <cstddef>

namespace diaphane {

class FrameBudget {
 public:
  struct Quality {
    double stepFactor = 1.0;       // times the ray step at full quality
    double resolutionScale = 1.0;  // of the eye's (or view's) size, on each axis
  };
  static constexpr std::size_t kLevels = 6;
  // Frames well under budget (below kComfortable of it) before the quality climbs one level.
  static constexpr int kFramesToClimb = 30;
  static constexpr double kComfortable = 0.6;

  explicit FrameBudget(double budgetMs) : budgetMs_(budgetMs) {}
  void setBudget(double budgetMs) { budgetMs_ = budgetMs; }
  [[nodiscard]] double budgetMs() const { return budgetMs_; }
  // The quality to render the next frame at.
  [[nodiscard]] Quality quality() const;
  [[nodiscard]] std::size_t level() const { return level_; }
  // The time the last frame took at quality().
  void record(double frameMs);

 private:
  double budgetMs_;
  std::size_t level_ = 0;
  int comfortableFrames_ = 0;
};

}  // namespace diaphane
