#pragma once
// Writes a whole file atomically: the bytes go to a temporary file beside the target, are flushed
// to disk, and only then renamed over the target. A failure at any point leaves the old file as
// it was and throws LoadError(WriteFailed) naming the target.
#include <string>
#include <string_view>

namespace diaphane {

class AtomicFileWriter {
 public:
  static void write(const std::string& path, std::string_view bytes);
};

}  // namespace diaphane
