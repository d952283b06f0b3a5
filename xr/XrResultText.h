#pragma once
// The name of an OpenXR result ("XR_ERROR_RUNTIME_UNAVAILABLE"), without an instance: the
// loader's xrResultToString needs one, and the failures worth naming happen before there is one.
#include <openxr/openxr.h>
#include <string>

namespace diaphane::xr {

std::string xrResultText(XrResult result);

}  // namespace diaphane::xr
