#pragma once
// Asks the OpenXR loader whether a runtime is installed and offers XR_KHR_opengl_enable. Cheap:
// it lists the runtime's extensions and creates no instance, so it can run at startup and when
// the View menu opens while no runtime was found (a runtime started later is then found).
// The Khronos loader prints its errors to stderr; a missing runtime is the usual case on a
// desktop, so the loader is kept quiet (XR_LOADER_DEBUG=none) unless verbose logging is on
// (DIAPHANE_VERBOSE=1, or `diaphane --verbose`) or the user set XR_LOADER_DEBUG themselves.
#include "xr/XrAvailability.h"

namespace diaphane::xr {

class OpenXrRuntimeProbe {
 public:
  static XrAvailability probe();
  // Called before the first loader call of the process: the loader reads XR_LOADER_DEBUG once.
  static void quietLoaderUnlessVerbose();
};

}  // namespace diaphane::xr
