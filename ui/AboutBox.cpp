#include "ui/AboutBox.h"

#include <QMessageBox>

#include "util/LibraryVersions.h"

namespace diaphane::ui {

QString AboutBox::text(const QString& openGl) {
  QString libraries = QStringLiteral("<li>Qt %1</li>").arg(QString::fromLatin1(qVersion()));
  for (const auto& [name, version] : libraryVersions()) {
    libraries += QStringLiteral("<li>%1 %2</li>")
                     .arg(QString::fromStdString(name), QString::fromStdString(version));
  }
  QString about = QStringLiteral("<h3>Diaphane %1</h3>").arg(QStringLiteral(DIAPHANE_VERSION));
  about += QStringLiteral("<p>%1</p>")
               .arg(tr("A workstation to review a CT or MR volume with the 3D models of the "
                       "patient's tissues."));
  about += QStringLiteral("<p><b>%1</b></p>").arg(tr("Not for diagnostic use."));
  about += QStringLiteral("<p>%1</p><ul>%2</ul>").arg(tr("Libraries:"), libraries);
  if (!openGl.isEmpty())
    about += QStringLiteral("<p>%1 %2</p>").arg(tr("OpenGL:"), openGl.toHtmlEscaped());
  return about;
}

void AboutBox::show(QWidget* parent, const QString& openGl) {
  QMessageBox::about(parent, tr("About Diaphane"), text(openGl));
}

}  // namespace diaphane::ui
