#pragma once
// The versions of the libraries this build uses, for the About box and bug reports. Taken from
// the libraries themselves where they say it at run time (so a changed shared library shows).
#include <string>
#include <utility>
#include <vector>

namespace diaphane {

// (library name, version) in a fixed order.
[[nodiscard]] std::vector<std::pair<std::string, std::string>> libraryVersions();

}  // namespace diaphane
