#include "xr/OpenXrRuntimeProbe.h"

#include <openxr/openxr.h>
#include <openxr/openxr_platform_defines.h>

#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "xr/XrResultText.h"

#include "xr/XrStruct.h"

namespace diaphane::xr {
namespace {

constexpr const char* kOpenGlExtension = "XR_KHR_opengl_enable";

bool verboseLogging() {
  const char* verbose = std::getenv("DIAPHANE_VERBOSE");
  return verbose != nullptr && std::strcmp(verbose, "0") != 0 && verbose[0] != '\0';
}

}  // namespace

void OpenXrRuntimeProbe::quietLoaderUnlessVerbose() {
  if (verboseLogging() || std::getenv("XR_LOADER_DEBUG") != nullptr) return;
  setenv("XR_LOADER_DEBUG", "none", 0);
}

XrAvailability OpenXrRuntimeProbe::probe() {
  quietLoaderUnlessVerbose();
  XrAvailability availability;
  std::uint32_t count = 0;
  XrResult result = xrEnumerateInstanceExtensionProperties(nullptr, 0, &count, nullptr);
  std::vector<XrExtensionProperties> extensions(
      count, xrStruct<XrExtensionProperties>(XR_TYPE_EXTENSION_PROPERTIES));
  if (XR_SUCCEEDED(result) && count > 0) {
    result = xrEnumerateInstanceExtensionProperties(nullptr, count, &count, extensions.data());
  }
  if (result == XR_ERROR_RUNTIME_UNAVAILABLE) {
    availability.state = XrAvailability::State::NoRuntime;
    availability.detail = xrResultText(result);
    return availability;
  }
  if (XR_FAILED(result)) {
    availability.state = XrAvailability::State::Failed;
    availability.detail = xrResultText(result);
    return availability;
  }
  for (const XrExtensionProperties& extension : extensions) {
    if (std::strcmp(extension.extensionName, kOpenGlExtension) == 0) {
      availability.state = XrAvailability::State::Available;
      return availability;
    }
  }
  availability.state = XrAvailability::State::NoOpenGl;
  availability.detail = std::string("no ") + kOpenGlExtension;
  return availability;
}

}  // namespace diaphane::xr
