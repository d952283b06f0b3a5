#pragma once
// Help > About: the version, the libraries and the OpenGL implementation in use, and the
// statement that Diaphane is not for diagnostic use.
#include <QCoreApplication>
#include <QString>

class QWidget;

namespace diaphane::ui {

class AboutBox {
  Q_DECLARE_TR_FUNCTIONS(diaphane::ui::AboutBox)

 public:
  // `openGl` names the GL implementation (vendor, renderer, version), empty when unknown.
  [[nodiscard]] static QString text(const QString& openGl);
  static void show(QWidget* parent, const QString& openGl);
};

}  // namespace diaphane::ui
