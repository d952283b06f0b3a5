#pragma once
#include <string>
#include <vector>

namespace diaphane::app {

// `diaphane info PATH... [--json]`: describes what each path holds. Returns 0 when every path
// loaded, 1 when any failed or gave nothing to read, as a DICOM file whose pixel data is refused
// (each failure printed with its file and reason).
int runInfo(const std::vector<std::string>& paths, bool json);

}  // namespace diaphane::app
