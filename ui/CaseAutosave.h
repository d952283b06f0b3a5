#pragma once
// Keeps the open case's unsaved work safe from a crash. While the visual state differs from the
// last save or open, it is written `delay()` after the last change (2 s by default) into
// `<AppLocalDataLocation>/autosave/`, never next to the source data or over the user's case file.
// A session (one window) keeps three files there, named by its session id:
// - `<id>.diaphane.json`: a case file of the unsaved state naming the same source data, with the
//   user's own case file (if any) under the top-level key "autosave";
// - `<id>.opened.diaphane.json`: a case file of the state at the last save or open, what undo goes
//   back to after a recovery;
// - `<id>.lock`: held while the session runs (AutosaveLock), so that no other Diaphane takes the
//   autosave of a session still running.
// Both case files are written atomically (AtomicFileWriter). They are removed when the state is
// saved or undone back to the saved one, when the case is closed or replaced, and when the window
// goes away normally; only a session that dies leaves them, for RecoverableAutosave to find.
#include <QObject>
#include <QString>
#include <QTimer>
#include <functional>

#include "model/VisualState.h"
#include "ui/AutosaveLock.h"

class QUndoStack;

namespace diaphane {
class Case;
}

namespace diaphane::ui {

class CaseAutosave : public QObject {
  Q_OBJECT
 public:
  using ShownCase = std::function<const Case*()>;
  static constexpr int kDefaultDelayMs = 2000;
  static constexpr const char* kAutosaveSuffix = ".diaphane.json";
  static constexpr const char* kOpenedSuffix = ".opened.diaphane.json";
  static constexpr const char* kLockSuffix = ".lock";
  static constexpr const char* kRecordKey = "autosave";  // {"caseFile": the user's case file}

  // Follows the clean state of `history`, the undo stack of the case `shownCase` returns.
  CaseAutosave(QUndoStack* history, ShownCase shownCase, QObject* parent = nullptr);
  ~CaseAutosave() override;  // removes this session's files: the window went away normally

  // Where the autosaves live (created on the first write).
  [[nodiscard]] static QString folder();

  // A case was opened or closed: its state is the saved one, and the autosave of the case before
  // it goes.
  void caseOpened();
  // The user's own case file, where a save goes; empty when there is none yet.
  void setCaseFile(const QString& caseFile) { caseFile_ = caseFile; }
  void setDelay(int milliseconds) { timer_.setInterval(milliseconds); }
  [[nodiscard]] int delay() const { return timer_.interval(); }
  // Writes at once instead of after the delay (when there is unsaved work).
  void writeNow();
  // Stops and removes this session's autosave: the work was saved, discarded or closed.
  void remove();
  [[nodiscard]] QString path() const;        // the autosave of the unsaved state
  [[nodiscard]] QString openedPath() const;  // the state at the last save or open

 signals:
  void written(const QString& path);
  void failed(const QString& message);

 private:
  void onIndexChanged();
  void onCleanChanged(bool clean);
  void write(const Case& shown);
  [[nodiscard]] QString filePath(const char* suffix) const;
  [[nodiscard]] bool prepareFolder();

  QUndoStack* history_;
  ShownCase shownCase_;
  QTimer timer_;
  QString sessionId_;
  QString folder_;  // canonical, once created
  QString caseFile_;
  VisualState openedState_;
  AutosaveLock lock_;
};

}  // namespace diaphane::ui
