#pragma once
// A DICOM UID as logs and messages show it: a short hash, never the UID itself. UIDs are
// patient-linkable (a series UID identifies one examination of one patient in the hospital's
// archive), so diagnostics, stderr and `diaphane info`'s text name a series by this label; only
// case files and machine-readable output keep the real UID, since loading needs it.
#include <string>

namespace diaphane {

class UidLabel {
 public:
  // "uid-" and 12 hex digits of the FNV-1a 64-bit hash of `uid`; the same UID always gives the
  // same label, so two messages about one series can be matched. Empty for an empty UID.
  static std::string of(const std::string& uid);
};

}  // namespace diaphane
