#pragma once
// A failed OpenXR call: names the call and its result ("xrCreateSession: XR_ERROR_...").
#include <openxr/openxr.h>
#include <stdexcept>
#include <string>

#include "xr/XrResultText.h"

namespace diaphane::xr {

class XrFailure : public std::runtime_error {
 public:
  XrFailure(const std::string& call, XrResult result)
      : std::runtime_error(call + ": " + xrResultText(result)), result_(result) {}
  explicit XrFailure(const std::string& what) : std::runtime_error(what) {}
  [[nodiscard]] XrResult result() const { return result_; }

  // Throws when `result` is a failure (warnings such as XR_SESSION_LOSS_PENDING pass).
  static void check(XrResult result, const char* call) {
    if (XR_FAILED(result)) throw XrFailure(call, result);
  }

 private:
  XrResult result_ = XR_ERROR_RUNTIME_FAILURE;
};

}  // namespace diaphane::xr
