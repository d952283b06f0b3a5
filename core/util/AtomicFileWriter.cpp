#include "util/AtomicFileWriter.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "model/LoadError.h"

namespace diaphane {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& reason) {
  throw LoadError(DiagnosticCode::WriteFailed, path, {{"reason", reason}});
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

// Flushes the folder entry too, so that the rename itself survives a power cut.
void syncFolder(const std::filesystem::path& folder) {
  const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd >= 0) {
    (void)::fsync(fd);
    ::close(fd);
  }
}

// A rename would replace a read-only file whenever its folder is writable (and always for root),
// so honour the file's own write bits explicitly.
void refuseReadOnlyTarget(const std::filesystem::path& target) {
  std::error_code error;
  const auto status = std::filesystem::status(target, error);
  if (error || !std::filesystem::exists(status)) return;
  const auto writeBits = std::filesystem::perms::owner_write | std::filesystem::perms::group_write |
                         std::filesystem::perms::others_write;
  if ((status.permissions() & writeBits) == std::filesystem::perms::none) {
    fail(target.string(), "the file is read-only");
  }
}

}  // namespace

void AtomicFileWriter::write(const std::string& path, std::string_view bytes) {
  const std::filesystem::path target(path);
  const std::filesystem::path folder = target.parent_path();
  refuseReadOnlyTarget(target);
  std::string pattern = (folder / ("." + target.filename().string() + ".XXXXXX")).string();
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0) fail(path, errnoText());
  try {
    writeAll(fd, bytes, path);
    if (::fsync(fd) != 0) fail(path, errnoText());
    if (::close(fd) != 0) {
      (void)::unlink(pattern.c_str());
      fail(path, errnoText());
    }
  } catch (...) {
    ::close(fd);
    (void)::unlink(pattern.c_str());
    throw;
  }
  // Keep the target's permissions when replacing it, as an editor would.
  std::error_code ignored;
  const auto status = std::filesystem::status(target, ignored);
  if (!ignored && std::filesystem::exists(status)) {
    std::filesystem::permissions(pattern, status.permissions(), ignored);
  } else {
    std::filesystem::permissions(pattern, std::filesystem::perms(0644), ignored);
  }
  if (std::rename(pattern.c_str(), path.c_str()) != 0) {
    const std::string reason = errnoText();
    (void)::unlink(pattern.c_str());
    fail(path, reason);
  }
  syncFolder(folder);
}

}  // namespace diaphane
