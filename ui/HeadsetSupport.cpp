#include "ui/HeadsetSupport.h"

#ifdef DIAPHANE_WITH_OPENXR
#include "xr/OpenXrRuntimeProbe.h"
#endif

namespace diaphane::ui {

HeadsetSupport::Availability HeadsetSupport::check() {
#ifdef DIAPHANE_WITH_OPENXR
  const xr::XrAvailability probed = xr::OpenXrRuntimeProbe::probe();
  const QString detail = QString::fromStdString(probed.detail);
  switch (probed.state) {
    case xr::XrAvailability::State::Available: return {true, {}};
    case xr::XrAvailability::State::NoRuntime:
      return {false, tr("No OpenXR runtime is installed or running (%1). Start Monado or SteamVR "
                        "with the headset "
                        "connected, then open this menu again.")
                         .arg(detail)};
    case xr::XrAvailability::State::NoOpenGl:
      return {false, tr("The OpenXR runtime cannot show OpenGL frames (%1).").arg(detail)};
    case xr::XrAvailability::State::Failed: break;
  }
  return {false, tr("The OpenXR runtime failed to answer (%1).").arg(detail)};
#else
  return {
      false,
      tr("This build of Diaphane has no OpenXR support (built with DIAPHANE_WITH_OPENXR off).")};
#endif
}

}  // namespace diaphane::ui
