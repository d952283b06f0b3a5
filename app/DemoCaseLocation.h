#pragma once
#include <string>

namespace diaphane::app {

// The bundled demo case: installed under share/diaphane/demo beside the binary, or data/demo in
// the source tree for a build that is not installed. Empty when neither exists.
std::string findDemoCase(const std::string& executablePath);

}  // namespace diaphane::app
