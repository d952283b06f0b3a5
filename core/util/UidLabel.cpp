#include "util/UidLabel.h"

#include <cstdint>
#include <cstdio>

namespace diaphane {

std::string UidLabel::of(const std::string& uid) {
  if (uid.empty()) return {};
  std::uint64_t hash = 14695981039346656037ULL;
  for (const char c : uid) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ULL;
  }
  char text[24] = {};
  std::snprintf(text, sizeof text, "uid-%012llx", static_cast<unsigned long long>(hash >> 16U));
  return text;
}

}  // namespace diaphane
