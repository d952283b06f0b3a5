#pragma once
// The full-quality frame of what the 3D view shows now, as the widget shows it, once the view
// has refined to it (header-only: the ui tests link ui, the support libraries do not).
#include <QImage>
#include <QSignalSpy>

#include "ui/RenderView.h"

namespace diaphane::test {

inline bool waitForConvergedFrame(ui::RenderView* view, int timeoutMs = 120000) {
  QSignalSpy converged(view, &ui::RenderView::frameConverged);
  view->update();
  while (!view->isConverged()) {
    if (!converged.wait(timeoutMs)) return false;
  }
  return true;
}

inline QImage renderedFrame(ui::RenderView* view) {
  if (!waitForConvergedFrame(view)) return {};
  return view->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
}

}  // namespace diaphane::test
