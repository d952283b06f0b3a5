#pragma once
// Runs work(0..count-1) on a few threads. The calling thread works too and is the only one that
// reports progress, so a progress callback never runs on a worker. The first exception stops
// the remaining work and is rethrown on the calling thread.
#include <cstddef>
#include <functional>

namespace diaphane {

class DicomParallelFor {
 public:
  static void run(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& work,
                  const std::function<void(std::size_t done)>& onProgress);
};

}  // namespace diaphane
