#pragma once
// A message from a printf format with up to four numbers, all passed as double, for the
// failure messages of numeric checks.
#include <cstdio>
#include <string>

namespace diaphane::test {

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
inline std::string numberText(const char* format, double a, double b = 0.0, double c = 0.0,
                              double d = 0.0) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, format, a, b, c, d);
  return buffer;
}
#pragma GCC diagnostic pop

}  // namespace diaphane::test
