// Compiled, not run, by the unit.DiagnosticParameterCheck* tests (tests/CMakeLists.txt): as it
// stands it must compile; with one of the macros below it must not, and the compiler must say
// why. The gantry-tilt warning once passed "angle" to a template that wants {degrees}.
#include <string>

#include "model/Diagnostic.h"

using diaphane::Diagnostic;
using diaphane::DiagnosticCode;

Diagnostic correct(const std::string& degrees) {
  return Diagnostic::of<DiagnosticCode::GantryTilt>("a.dcm", {"degrees", degrees});
}

#ifdef DIAPHANE_WRONG_NAME
Diagnostic wrongName(const std::string& degrees) {
  return Diagnostic::of<DiagnosticCode::GantryTilt>("a.dcm", {"angle", degrees});
}
#endif

#ifdef DIAPHANE_MISSING_VALUE
Diagnostic missingValue() {
  return Diagnostic::of<DiagnosticCode::Truncated>("a.dcm", {"what", "pixel data"},
                                                   {"expected", "1 KiB"});
}
#endif

#ifdef DIAPHANE_EXTRA_VALUE
Diagnostic extraValue(const std::string& degrees) {
  return Diagnostic::of<DiagnosticCode::GantryTilt>("a.dcm", {"degrees", degrees}, {"axis", "z"});
}
#endif

#ifdef DIAPHANE_WRONG_ORDER
Diagnostic wrongOrder() {
  return Diagnostic::of<DiagnosticCode::MissingSlices>("a.dcm", {"position", "6"}, {"count", "1"});
}
#endif

#ifdef DIAPHANE_REASON_CODE
Diagnostic notAReasonCode() {
  return Diagnostic::withReason(DiagnosticCode::GantryTilt, "a.dcm", "tilted");
}
#endif
