#pragma once
// Median, minimum and maximum of a set of timings, and a stopwatch in milliseconds.
#include <chrono>
#include <vector>

namespace diaphane::bench {

struct TimingSummary {
  double median = 0.0;
  double min = 0.0;
  double max = 0.0;

  [[nodiscard]] static TimingSummary of(std::vector<double> values);
};

using Clock = std::chrono::steady_clock;

[[nodiscard]] double millisecondsSince(Clock::time_point start);

}  // namespace diaphane::bench
