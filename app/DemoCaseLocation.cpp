#include "DemoCaseLocation.h"

#include <filesystem>

namespace diaphane::app {

std::string findDemoCase(const std::string& executablePath) {
  namespace fs = std::filesystem;
  const fs::path binFolder = fs::absolute(executablePath).parent_path();
  const fs::path candidates[] = {
      binFolder / "../share/diaphane/demo/demo.diaphane.json",
      fs::path(DIAPHANE_SOURCE_DIR) / "data/demo/demo.diaphane.json",
  };
  std::error_code error;
  for (const fs::path& candidate : candidates) {
    if (fs::is_regular_file(candidate, error)) return fs::canonical(candidate, error).string();
  }
  return {};
}

}  // namespace diaphane::app
