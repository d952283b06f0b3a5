#pragma once
// The benchmark's outputs: results.json (one record per point, with the machine), a CSV of the
// same, and a Markdown table per scene.
#include <string>
#include <vector>

#include "BenchRecord.h"

namespace diaphane::bench {

struct MachineInfo {
  std::string gl;   // renderer, vendor, version
  std::string cpu;  // model and hardware threads
  std::string date;
};

class ResultWriter {
 public:
  static bool writeJson(const std::string& path, const MachineInfo& machine,
                        const std::vector<BenchRecord>& records);
  static bool writeCsv(const std::string& path, const std::vector<BenchRecord>& records);
  static std::string markdown(const std::vector<BenchRecord>& records);
};

}  // namespace diaphane::bench
