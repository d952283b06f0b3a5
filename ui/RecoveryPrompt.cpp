#include "ui/RecoveryPrompt.h"

#include <QFileInfo>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>

#include "ui/RecoverableAutosave.h"

namespace diaphane::ui {

RecoveryPrompt::Answer RecoveryPrompt::ask(QWidget* parent, const RecoverableAutosave& found) {
  const QString name =
      found.caseName().isEmpty() ? QFileInfo(found.caseFile()).fileName() : found.caseName();
  QMessageBox box(
      QMessageBox::Question, tr("Recover unsaved changes"),
      tr("Diaphane did not quit normally. Changes to \"%1\" that were not saved were kept "
         "automatically (%2). Restore them?")
          .arg(name, QLocale().toString(found.lastModified(), QLocale::ShortFormat)),
      QMessageBox::NoButton, parent);
  box.setInformativeText(
      tr("Restoring opens them as unsaved changes; your case file stays as it is "
         "until you save."));
  QPushButton* restore = box.addButton(tr("Restore"), QMessageBox::AcceptRole);
  restore->setObjectName(QStringLiteral("restoreAutosave"));
  QPushButton* discard = box.addButton(tr("Discard"), QMessageBox::DestructiveRole);
  discard->setObjectName(QStringLiteral("discardAutosave"));
  box.setDefaultButton(restore);
  box.exec();
  if (box.clickedButton() == restore) return Answer::Restore;
  return box.clickedButton() == discard ? Answer::Discard : Answer::Later;
}

void RecoveryPrompt::reportUnrecoverable(QWidget* parent, const QString& problem,
                                         const QString& setAsideIn) {
  QMessageBox::warning(parent, tr("Cannot recover unsaved changes"),
                       tr("The changes kept from a session that did not quit normally cannot be "
                          "restored: %1\nThe file was moved to %2.")
                           .arg(problem, setAsideIn));
}

}  // namespace diaphane::ui
