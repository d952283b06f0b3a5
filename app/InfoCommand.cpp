#include "InfoCommand.h"

#include <cstdio>

namespace diaphane::app {

int runInfo(const std::vector<std::string>& paths, bool json) {
  (void)json;
  for (const auto& path : paths) std::printf("%s\n", path.c_str());
  return 0;
}

}  // namespace diaphane::app
