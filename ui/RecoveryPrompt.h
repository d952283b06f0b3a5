#pragma once
// What the window asks at start about the work of a session that died: restore it or discard
// it, and what it says when that work cannot be read. The buttons have object names
// ("restoreAutosave", "discardAutosave") so that tests answer the real dialog.
#include <QCoreApplication>
#include <QString>

class QWidget;

namespace diaphane::ui {

class RecoverableAutosave;

class RecoveryPrompt {
  Q_DECLARE_TR_FUNCTIONS(RecoveryPrompt)

 public:
  // Later: the dialog was closed without a choice; the work stays for the next start.
  enum class Answer { Restore, Discard, Later };
  static Answer ask(QWidget* parent, const RecoverableAutosave& found);
  static void reportUnrecoverable(QWidget* parent, const QString& problem,
                                  const QString& setAsideIn);
};

}  // namespace diaphane::ui
