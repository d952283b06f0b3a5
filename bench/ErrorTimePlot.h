#pragma once
// A PNG plot per scene of error (RMSE, LSB) against frame time (ms), both on log axes, one
// curve per method and size, drawn with QPainter.
#include <string>
#include <vector>

#include "BenchRecord.h"

namespace diaphane::bench {

class ErrorTimePlot {
 public:
  // Plots the records of `scene`; false when there is nothing to plot or the file cannot be
  // written.
  static bool write(const std::string& path, const std::string& scene,
                    const std::vector<BenchRecord>& records);
};

}  // namespace diaphane::bench
