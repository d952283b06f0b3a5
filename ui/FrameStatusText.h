#pragma once
// The status bar's account of a frame: frame time, the GPU time of each pass, fragments and node
// memory; or the renderer's warning when the node budget or the layer limit was hit (never
// silent).
#include <QString>

#include "FrameStatistics.h"

namespace diaphane::ui {

struct FrameStatusText {
  QString text;
  bool warning = false;
};

[[nodiscard]] FrameStatusText describeFrame(const render::FrameStatistics& statistics);

}  // namespace diaphane::ui
