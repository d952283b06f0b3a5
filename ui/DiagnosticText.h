#pragma once
// Turns a core Diagnostic into translated text for dialogs and the status bar. The English
// templates come from core (messageTemplate) and are translated in the "Diagnostic" context.
#include <QString>

#include "model/Diagnostic.h"

namespace diaphane::ui {

class DiagnosticText {
 public:
  static QString describe(const Diagnostic& diagnostic);
};

}  // namespace diaphane::ui
