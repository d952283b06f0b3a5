#include "util/AtomicFileWriter.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "model/LoadError.h"

namespace diaphane {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kRandomCharacters = 6;  // mkstemp's "XXXXXX"
constexpr int kCreateAttempts = 8;

[[noreturn]] void fail(const std::string& path, const std::string& reason) {
  throw LoadError(Diagnostic::of<DiagnosticCode::WriteFailed>(path, {"reason", reason}));
}

std::string errnoText() { return std::strerror(errno); }

void writeAll(int fd, std::string_view bytes, const std::string& path) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t written = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (written < 0) {
      if (errno == EINTR) continue;
      fail(path, errnoText());
    }
    done += static_cast<std::size_t>(written);
  }
}

fs::path folderOf(const fs::path& target) {
  return target.parent_path().empty() ? fs::path(".") : target.parent_path();
}

// Flushes the folder entry too, so that the rename itself survives a power cut.
void syncFolder(const fs::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    (void)::fsync(fd);
    ::close(fd);
  }
}

bool hasWriteBits(fs::perms permissions) {
  const auto writeBits = fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write;
  return (permissions & writeBits) != fs::perms::none;
}

// A rename would replace a read-only file whenever its folder is writable (and always for root),
// so honour the file's own write bits explicitly.
void refuseReadOnlyTarget(const fs::path& target) {
  std::error_code error;
  const auto status = fs::status(target, error);
  if (error || !fs::exists(status)) return;
  if (!hasWriteBits(status.permissions())) fail(target.string(), "the file is read-only");
}

// Root may create and rename files in a folder without write bits; a folder the user made
// read-only keeps its files as they are, for everyone.
void refuseReadOnlyFolder(const fs::path& target) {
  std::error_code error;
  const auto status = fs::status(folderOf(target), error);
  if (error || !fs::is_directory(status)) return;  // mkstemp says what is wrong with it
  if (!hasWriteBits(status.permissions())) fail(target.string(), "its folder is read-only");
}

// Whether `path` still names the file open as `fd`: a cleaner may have removed a temporary
// between its creation and its lock.
bool stillNamed(int fd, const std::string& path) {
  struct stat opened {};
  struct stat named {};
  return ::fstat(fd, &opened) == 0 && ::lstat(path.c_str(), &named) == 0 &&
         opened.st_dev == named.st_dev && opened.st_ino == named.st_ino;
}

// Creates the temporary file and takes its lock; `temporary` receives its name.
int createLockedTemporary(const std::string& target, std::string& temporary) {
  for (int attempt = 0; attempt < kCreateAttempts; ++attempt) {
    temporary = AtomicFileWriter::temporaryPrefix(target) + "XXXXXX";
    const int fd = ::mkostemp(temporary.data(), O_CLOEXEC);
    if (fd < 0) fail(target, "cannot create a temporary file beside it: " + errnoText());
    if (::flock(fd, LOCK_EX) == 0 && stillNamed(fd, temporary)) return fd;
    ::close(fd);
  }
  fail(target, "cannot lock a temporary file beside it");
}

void writeTemporary(int fd, std::string_view bytes, const std::string& temporary,
                    const std::string& target) {
  try {
    writeAll(fd, bytes, target);
    if (::fsync(fd) != 0) fail(target, errnoText());
  } catch (...) {
    (void)::unlink(temporary.c_str());
    ::close(fd);
    throw;
  }
}

// Keep the target's permissions when replacing it, as an editor would.
void copyPermissions(const fs::path& target, const std::string& temporary) {
  std::error_code ignored;
  const auto status = fs::status(target, ignored);
  const fs::perms permissions =
      !ignored && fs::exists(status) ? status.permissions() : fs::perms(0644);
  fs::permissions(temporary, permissions, ignored);
}

// Removes `candidate` when no living writer holds its lock.
void removeIfOrphaned(const fs::path& candidate) {
  const int fd = ::open(candidate.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return;
  struct stat status {};
  if (::fstat(fd, &status) == 0 && S_ISREG(status.st_mode) && ::flock(fd, LOCK_EX | LOCK_NB) == 0 &&
      stillNamed(fd, candidate.string())) {
    (void)::unlink(candidate.c_str());
  }
  ::close(fd);
}

}  // namespace

std::string AtomicFileWriter::temporaryPrefix(const std::string& path) {
  const fs::path target(path);
  return (target.parent_path() / ("." + target.filename().string() + ".writing-")).string();
}

void AtomicFileWriter::removeOrphanedTemporaries(const std::string& path) {
  const std::string prefix = fs::path(temporaryPrefix(path)).filename().string();
  std::vector<fs::path> candidates;
  std::error_code error;
  for (fs::directory_iterator entry(folderOf(path), error), end; !error && entry != end;
       entry.increment(error)) {
    const std::string name = entry->path().filename().string();
    if (name.size() == prefix.size() + kRandomCharacters && name.starts_with(prefix)) {
      candidates.push_back(entry->path());
    }
  }
  for (const fs::path& candidate : candidates) removeIfOrphaned(candidate);
}

void AtomicFileWriter::write(const std::string& path, std::string_view bytes) {
  const fs::path target(path);
  refuseReadOnlyTarget(target);
  refuseReadOnlyFolder(target);
  removeOrphanedTemporaries(path);
  std::string temporary;
  const int fd = createLockedTemporary(path, temporary);
  writeTemporary(fd, bytes, temporary, path);
  copyPermissions(target, temporary);
  // The lock is held until the temporary has its final name, so no cleaner can take it first.
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string reason = errnoText();
    (void)::unlink(temporary.c_str());
    ::close(fd);
    fail(path, reason);
  }
  ::close(fd);  // the bytes are already on disk (fsync), so closing cannot lose them
  syncFolder(folderOf(target));
}

}  // namespace diaphane
