#pragma once
// How a load may report progress and be cancelled. Loaders call progress() now and then with the
// fraction done; when it returns false they stop with LoadError(Cancelled).
#include <functional>
#include <string>

namespace diaphane {

struct LoadOptions {
  std::function<bool(double fraction)> progress;
  unsigned threads = 0;  // 0: one per hardware thread

  // Reports progress; throws LoadError(Cancelled) naming `file` when the caller cancels.
  void report(double fraction, const std::string& file) const;
  [[nodiscard]] unsigned threadCount() const;
};

}  // namespace diaphane
