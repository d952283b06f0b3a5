#pragma once
// Thrown when a file cannot be turned into data. Carries the structured diagnostic.
#include <stdexcept>

#include "model/Diagnostic.h"

namespace diaphane {

class LoadError : public std::runtime_error {
 public:
  explicit LoadError(Diagnostic diagnostic);
  LoadError(DiagnosticCode code, std::string file,
            std::vector<std::pair<std::string, std::string>> params = {});

  [[nodiscard]] const Diagnostic& diagnostic() const noexcept { return diagnostic_; }

 private:
  Diagnostic diagnostic_;
};

}  // namespace diaphane
