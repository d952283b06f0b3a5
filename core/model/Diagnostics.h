#pragma once
// Collects the warnings a load produces, so that a load can succeed and still report trouble.
#include <mutex>
#include <string>
#include <vector>

#include "model/Diagnostic.h"

namespace diaphane {

class Diagnostics {
 public:
  // Keeps the diagnostic's severity (an error passed on, for one).
  void add(Diagnostic diagnostic);
  // Adds it as a warning or as information; make it with Diagnostic::of.
  void warn(Diagnostic diagnostic);
  void inform(Diagnostic diagnostic);
  void append(const Diagnostics& other);

  [[nodiscard]] std::vector<Diagnostic> items() const;
  [[nodiscard]] bool has(DiagnosticCode code) const;
  [[nodiscard]] bool empty() const;
  [[nodiscard]] std::size_t size() const;

 private:
  mutable std::mutex mutex_;  // decoding threads report concurrently
  std::vector<Diagnostic> items_;
};

}  // namespace diaphane
