#pragma once
// An exclusive lock on a file in the autosave folder, held with flock() for as long as the object
// lives. The kernel drops the lock of a process that dies, however it dies, so whoever can take
// the lock of a session knows that no running Diaphane owns that session's autosave; a session
// that is still running (this process or another) keeps it. The file holds the owner's process
// id, for people looking at the folder; the lock, not the id, is what counts, so a reused id
// cannot fool it.
#include <QString>

namespace diaphane::ui {

class AutosaveLock {
 public:
  AutosaveLock() = default;
  // Takes the lock on `path` (creating the file when missing) without waiting; isHeld() says
  // whether it did.
  explicit AutosaveLock(const QString& path);
  AutosaveLock(AutosaveLock&& other) noexcept;
  AutosaveLock& operator=(AutosaveLock&& other) noexcept;
  AutosaveLock(const AutosaveLock&) = delete;
  AutosaveLock& operator=(const AutosaveLock&) = delete;
  ~AutosaveLock();  // releases the lock and leaves the file

  [[nodiscard]] bool isHeld() const { return fd_ >= 0; }
  // Deletes the lock file while still holding the lock, then releases it.
  void removeFile();

 private:
  void release();

  QString path_;
  int fd_ = -1;
};

}  // namespace diaphane::ui
