#pragma once
// An OpenXR input or output structure with its type set and every other member zeroed, as the
// API requires (written once here, instead of brace-initialising only the type, which leaves the
// compiler warning about every member not named).
#include <openxr/openxr.h>

namespace diaphane::xr {

template <typename Structure>
Structure xrStruct(XrStructureType type) {
  Structure value{};
  value.type = type;
  return value;
}

}  // namespace diaphane::xr
