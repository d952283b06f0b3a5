#include "xr/XrResultText.h"

#include <openxr/openxr_reflection.h>

namespace diaphane::xr {

std::string xrResultText(XrResult result) {
  switch (result) {
#define DIAPHANE_XR_RESULT_CASE(name, value) \
  case name: return #name;
    XR_LIST_ENUM_XrResult(DIAPHANE_XR_RESULT_CASE)
#undef DIAPHANE_XR_RESULT_CASE
            default : return "XrResult " +
                      std::to_string(static_cast<int>(result));
  }
}

}  // namespace diaphane::xr
