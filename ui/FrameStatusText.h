#pragma once
// The status bar's account of a frame: frame time, the GPU time of each pass, fragments and node
// memory; or the renderer's warning when the node budget or the layer limit was hit (never
// silent).
#include <QCoreApplication>
#include <QString>

#include "render/FrameStatistics.h"

namespace diaphane::ui {

struct FrameStatusText {
  Q_DECLARE_TR_FUNCTIONS(diaphane::ui::FrameStatusText)

 public:
  QString text;
  bool warning = false;

  [[nodiscard]] static FrameStatusText describe(const render::FrameStatistics& statistics);
};

}  // namespace diaphane::ui
