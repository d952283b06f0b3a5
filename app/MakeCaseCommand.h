#pragma once
#include <string>
#include <vector>

namespace diaphane::app {

// `diaphane make-case OUT.diaphane.json INPUT...`: loads the inputs (an image, segmentations,
// meshes), writes every mask or label-map segment's extracted surface as a .vtp mesh into
// meshes/ beside OUT, and saves a case file that names them. Returns 0 ok, 1 input error.
int runMakeCase(const std::string& output, const std::vector<std::string>& inputs,
                const std::string& name);

}  // namespace diaphane::app
