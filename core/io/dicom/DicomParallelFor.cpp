#include "io/dicom/DicomParallelFor.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace diaphane {

void DicomParallelFor::run(std::size_t count, unsigned threads,
                           const std::function<void(std::size_t)>& work,
                           const std::function<void(std::size_t done)>& onProgress) {
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::atomic<bool> stop{false};
  std::exception_ptr failure;
  std::mutex failureMutex;
  const auto loop = [&](bool reports) {
    while (!stop.load()) {
      const std::size_t index = next.fetch_add(1);
      if (index >= count) break;
      try {
        work(index);
        const std::size_t finished = done.fetch_add(1) + 1;
        if (reports && onProgress) onProgress(finished);
      } catch (...) {
        const std::lock_guard lock(failureMutex);
        if (!failure) failure = std::current_exception();
        stop.store(true);
      }
    }
  };
  const std::size_t helpers =
      std::min<std::size_t>(threads > 0 ? threads - 1 : 0, count > 0 ? count - 1 : 0);
  std::vector<std::thread> pool;
  pool.reserve(helpers);
  for (std::size_t index = 0; index < helpers; ++index) pool.emplace_back(loop, false);
  loop(true);
  for (auto& thread : pool) thread.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace diaphane
