#pragma once
// The next frame the 3D view renders, as the widget shows it (header-only: the ui tests link ui,
// the support libraries do not).
#include <QImage>
#include <QSignalSpy>

#include "ui/RenderView.h"

namespace diaphane::test {

inline QImage renderedFrame(ui::RenderView* view) {
  QSignalSpy rendered(view, &ui::RenderView::frameRendered);
  view->update();
  if (!rendered.wait(60000)) return {};
  return view->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
}

}  // namespace diaphane::test
