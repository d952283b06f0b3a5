#include "util/HeapPolicy.h"

#include <cstdlib>
#include <string_view>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace diaphane {

bool HeapPolicy::applyToProcess() {
  const char* system = std::getenv("DIAPHANE_SYSTEM_HEAP");
  if (system != nullptr && std::string_view(system) == "1") return false;
#if defined(__GLIBC__)
  const bool trim = mallopt(M_TRIM_THRESHOLD, static_cast<int>(kKeptFreeBytes)) == 1;
  const bool mapped = mallopt(M_MMAP_THRESHOLD, static_cast<int>(kMappedFromBytes)) == 1;
  return trim && mapped;
#else
  return false;
#endif
}

}  // namespace diaphane
