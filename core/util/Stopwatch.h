#pragma once
// Wall time since it was started (or restarted), in milliseconds, on the steady clock.
#include <chrono>

namespace diaphane {

class Stopwatch {
 public:
  Stopwatch() : start_(Clock::now()) {}
  void restart() { start_ = Clock::now(); }
  [[nodiscard]] double elapsedMs() const {
    return std::chrono::duration<double, std::milli>(Clock::now() - start_).count();
  }
  // The steady clock's time in milliseconds, to compare moments across classes.
  [[nodiscard]] static double nowMs() {
    return std::chrono::duration<double, std::milli>(Clock::now().time_since_epoch()).count();
  }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_;
};

}  // namespace diaphane
