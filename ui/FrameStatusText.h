#pragma once
// The status bar's account of a frame: frame time, the GPU time of each pass, fragments and node
// memory; or the renderer's warning when the node budget or the layer limit was hit (never
// silent); or, while the view refines, how far the next frame has got.
#include <QCoreApplication>
#include <QString>

#include "model/FrameQuality.h"
#include "render/FrameStatistics.h"

namespace diaphane::ui {

struct FrameStatusText {
  Q_DECLARE_TR_FUNCTIONS(diaphane::ui::FrameStatusText)

 public:
  QString text;
  bool warning = false;

  [[nodiscard]] static FrameStatusText describe(const render::FrameStatistics& statistics);
  // While a better frame is on its way: how far it has got, and what the view shows meanwhile.
  [[nodiscard]] static FrameStatusText refinement(double progress, const FrameQuality& shown);
};

}  // namespace diaphane::ui
