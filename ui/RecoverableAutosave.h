#pragma once
// The unsaved work of a Diaphane session that died, found in the autosave folder at start (see
// CaseAutosave for the files). Finding it takes the dead session's lock, so that a second Diaphane
// starting at the same time does not offer the same work, and the autosave of a session still
// running (its lock held, in this process or another) is never found. The lock is kept until the
// work is restored, discarded or set aside; an object dropped without any of these leaves the
// autosave for the next start.
#include <QDateTime>
#include <QString>
#include <optional>
#include <vector>

#include "model/VisualState.h"
#include "ui/AutosaveLock.h"

namespace diaphane::ui {

class RecoverableAutosave {
 public:
  // Every abandoned autosave in `folder`, newest first. Lock files left without an autosave (a
  // session that died before it had anything to save) are removed on the way.
  static std::vector<RecoverableAutosave> findAll(const QString& folder);

  [[nodiscard]] QString path() const { return path_; }
  [[nodiscard]] QString caseName() const { return caseName_; }
  // The user's own case file, where a save goes; empty when the case had none.
  [[nodiscard]] QString caseFile() const { return caseFile_; }
  [[nodiscard]] QDateTime lastModified() const { return lastModified_; }
  // Why the autosave cannot be read; empty when it can.
  [[nodiscard]] QString problem() const { return problem_; }
  // The state at the dead session's last save or open, when its file reads and fits a case of
  // `segmentCount` segments: what undo goes back to.
  [[nodiscard]] std::optional<VisualState> openedState(std::size_t segmentCount) const;

  // Deletes the session's files (and temporaries a killed write left of them).
  void discard();
  // Moves the session's case files into `damaged/` beside them, out of the way of later starts,
  // and returns that folder.
  QString setAside();

 private:
  RecoverableAutosave(const QString& folder, const QString& sessionId, AutosaveLock lock);
  void read();
  [[nodiscard]] QString openedPath() const;

  QString folder_;
  QString sessionId_;
  QString path_;
  QString caseName_;
  QString caseFile_;
  QDateTime lastModified_;
  QString problem_;
  AutosaveLock lock_;
};

}  // namespace diaphane::ui
