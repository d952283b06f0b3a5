#pragma once
// How a load may report progress and be cancelled. Loaders call progress() now and then with the
// fraction done; when it returns false they stop with LoadError(Cancelled).
#include <chrono>
#include <functional>
#include <string>

namespace diaphane {

struct LoadOptions {
  std::function<bool(double fraction)> progress;
  unsigned threads = 0;  // 0: one per hardware thread
  // Decoding a DICOM series' pixel data stops with LoadError(DecompressionLimit) when it has
  // taken this long, checked before each file. Each file is bounded by the memory budget, so a
  // hostile series cannot keep the loader busy for longer than this and one file's decode.
  std::chrono::milliseconds decodeTimeLimit = std::chrono::minutes(5);

  // Reports progress; throws LoadError(Cancelled) naming `file` when the caller cancels.
  void report(double fraction, const std::string& file) const;
  [[nodiscard]] unsigned threadCount() const;
};

}  // namespace diaphane
