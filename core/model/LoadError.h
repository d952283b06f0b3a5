#pragma once
// Thrown when a file cannot be turned into data. Carries the structured diagnostic.
#include <stdexcept>

#include "model/Diagnostic.h"

namespace diaphane {

class LoadError : public std::runtime_error {
 public:
  // Made with Diagnostic::of, which checks the parameters against the code's template.
  explicit LoadError(Diagnostic diagnostic);

  [[nodiscard]] const Diagnostic& diagnostic() const noexcept { return diagnostic_; }

 private:
  Diagnostic diagnostic_;
};

}  // namespace diaphane
