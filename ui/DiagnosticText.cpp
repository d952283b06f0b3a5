#include "ui/DiagnosticText.h"

#include <QCoreApplication>

namespace diaphane::ui {

QString DiagnosticText::describe(const Diagnostic& diagnostic) {
  const QString translated =
      QCoreApplication::translate("Diagnostic", messageTemplate(diagnostic.code));
  const QString message =
      QString::fromStdString(fillTemplate(translated.toStdString(), diagnostic));
  if (diagnostic.file.empty()) return message;
  return QCoreApplication::translate("Diagnostic", "%1: %2")
      .arg(QString::fromStdString(diagnostic.file), message);
}

}  // namespace diaphane::ui
