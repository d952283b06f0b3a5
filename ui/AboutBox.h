#pragma once
// Help > About: the version, the libraries and the OpenGL implementation in use, and the
// statement that Diaphane is not for diagnostic use.
#include <QString>

class QWidget;

namespace diaphane::ui {

// `openGl` names the GL implementation (vendor, renderer, version), empty when unknown.
[[nodiscard]] QString aboutText(const QString& openGl);
void showAboutBox(QWidget* parent, const QString& openGl);

}  // namespace diaphane::ui
