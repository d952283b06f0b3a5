#include "ui/AutosaveLock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <QByteArray>
#include <QCoreApplication>
#include <utility>

namespace diaphane::ui {
namespace {

constexpr int kAttempts = 8;

// Whether `path` still names the open file: its holder may have deleted it between our open and
// our lock, and a lock on a deleted file guards nothing.
bool stillNamed(int fd, const QByteArray& path) {
  struct stat opened {};
  struct stat named {};
  return ::fstat(fd, &opened) == 0 && ::lstat(path.constData(), &named) == 0 &&
         opened.st_dev == named.st_dev && opened.st_ino == named.st_ino;
}

void writeProcessId(int fd) {
  const QByteArray id = QByteArray::number(QCoreApplication::applicationPid()) + '\n';
  if (::ftruncate(fd, 0) == 0)
    (void)!::pwrite(fd, id.constData(), static_cast<std::size_t>(id.size()), 0);
}

}  // namespace

AutosaveLock::AutosaveLock(const QString& path) : path_(path) {
  const QByteArray native = path.toLocal8Bit();
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    const int fd = ::open(native.constData(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (fd < 0) return;
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {  // a running session holds it
      ::close(fd);
      return;
    }
    if (stillNamed(fd, native)) {
      fd_ = fd;
      writeProcessId(fd);
      return;
    }
    ::close(fd);
  }
}

AutosaveLock::AutosaveLock(AutosaveLock&& other) noexcept
    : path_(std::move(other.path_)), fd_(std::exchange(other.fd_, -1)) {}

AutosaveLock& AutosaveLock::operator=(AutosaveLock&& other) noexcept {
  if (this != &other) {
    release();
    path_ = std::move(other.path_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

AutosaveLock::~AutosaveLock() { release(); }

void AutosaveLock::removeFile() {
  if (!isHeld()) return;
  (void)::unlink(path_.toLocal8Bit().constData());
  release();
}

void AutosaveLock::release() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

}  // namespace diaphane::ui
