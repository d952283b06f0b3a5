#pragma once
// What an exported image shows: which view, at what size, and its captions. Patient text is off
// by default (an exported image travels); the "Not for diagnostic use" mark is on.
#include <QSize>

namespace diaphane::ui {

struct ExportOptions {
  enum class View { ThreeD, Axial, Coronal, Sagittal };
  View view = View::ThreeD;
  QSize size{1280, 720};
  bool patientText = false;
  bool notForDiagnosticUseMark = true;
};

}  // namespace diaphane::ui
