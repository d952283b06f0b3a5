#pragma once
// Whether this workstation can start a headset session now, and if not, why, in the user's
// language: the build has no OpenXR (DIAPHANE_WITH_OPENXR off), no OpenXR runtime is installed
// or running, or the runtime cannot share OpenGL. The check is the loader's cheap one
// (xr::OpenXrRuntimeProbe): no instance is made, nothing is printed.
#include <QCoreApplication>
#include <QString>

namespace diaphane::ui {

class HeadsetSupport {
  Q_DECLARE_TR_FUNCTIONS(diaphane::ui::HeadsetSupport)

 public:
  struct Availability {
    bool available = false;
    QString reason;  // empty when available
  };
  [[nodiscard]] static Availability check();
};

}  // namespace diaphane::ui
