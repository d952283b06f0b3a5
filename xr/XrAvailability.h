#pragma once
// Whether a headset session can be started, and if not, why (in words for the user).
#include <string>

namespace diaphane::xr {

struct XrAvailability {
  enum class State {
    Available,  // a runtime with XR_KHR_opengl_enable answered
    NoRuntime,  // the loader found no runtime (XR_ERROR_RUNTIME_UNAVAILABLE)
    NoOpenGl,   // the runtime lacks XR_KHR_opengl_enable
    Failed,     // the loader or the runtime failed otherwise
  };
  State state = State::NoRuntime;
  std::string detail;  // when not Available: the OpenXR result, for the tooltip and the log

  [[nodiscard]] bool available() const { return state == State::Available; }
};

}  // namespace diaphane::xr
