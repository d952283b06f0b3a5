#pragma once
// Writes a whole file atomically: the bytes go to a temporary file beside the target, are flushed
// to disk, and only then renamed over the target. A failure at any point (a full disk, a size
// limit, a read-only file or folder, the process being killed) leaves the old file as it was; a
// failure that returns throws LoadError(WriteFailed) naming the target.
//
// The temporary file is ".<name>.writing-XXXXXX" in the target's folder. Its writer holds an
// exclusive flock() on it until the rename, so a temporary whose lock can be taken belongs to no
// living writer: it was left by one that was killed or lost power, and the next write to the same
// target removes it. Files of any other name are never touched.
#include <string>
#include <string_view>

namespace diaphane {

class AtomicFileWriter {
 public:
  static void write(const std::string& path, std::string_view bytes);
  // ".<name>.writing-": what the temporary files of `path` start with (six random characters
  // follow).
  [[nodiscard]] static std::string temporaryPrefix(const std::string& path);
  // Removes the temporary files of `path` left by dead writers (see above); never throws, and
  // leaves those of writers still running.
  static void removeOrphanedTemporaries(const std::string& path);
};

}  // namespace diaphane
