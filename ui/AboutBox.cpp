#include "AboutBox.h"

#include <QCoreApplication>
#include <QMessageBox>

#include "util/LibraryVersions.h"

namespace diaphane::ui {
namespace {

const char* const kContext = "diaphane::ui::AboutBox";

}  // namespace

QString aboutText(const QString& openGl) {
  QString libraries = QStringLiteral("<li>Qt %1</li>").arg(QString::fromLatin1(qVersion()));
  for (const auto& [name, version] : libraryVersions()) {
    libraries += QStringLiteral("<li>%1 %2</li>").arg(QString::fromStdString(name), QString::fromStdString(version));
  }
  QString text = QStringLiteral("<h3>Diaphane %1</h3>").arg(QStringLiteral(DIAPHANE_VERSION));
  text += QStringLiteral("<p>%1</p>").arg(QCoreApplication::translate(
      kContext, "A workstation to review a CT or MR volume with the 3D models of the patient's tissues."));
  text += QStringLiteral("<p><b>%1</b></p>").arg(QCoreApplication::translate(
      kContext, "Not for diagnostic use."));
  text += QStringLiteral("<p>%1</p><ul>%2</ul>").arg(QCoreApplication::translate(kContext, "Libraries:"), libraries);
  if (!openGl.isEmpty()) {
    text += QStringLiteral("<p>%1 %2</p>").arg(QCoreApplication::translate(kContext, "OpenGL:"), openGl.toHtmlEscaped());
  }
  return text;
}

void showAboutBox(QWidget* parent, const QString& openGl) {
  QMessageBox::about(parent, QCoreApplication::translate(kContext, "About Diaphane"), aboutText(openGl));
}

}  // namespace diaphane::ui
