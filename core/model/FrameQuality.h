#pragma once
// How a frame of the 3D view is cut down to keep up with the user: a lower resolution (shown
// scaled up) and a longer ray step. Full quality is the view's own size and step.
namespace diaphane {

struct FrameQuality {
  double resolutionScale = 1.0;  // of the view's size, on each axis
  double stepFactor = 1.0;       // times the full-quality ray step

  [[nodiscard]] bool full() const { return resolutionScale >= 1.0 && stepFactor <= 1.0; }
  bool operator==(const FrameQuality&) const = default;
};

}  // namespace diaphane
