#include "io/LoadOptions.h"

#include <algorithm>
#include <thread>

#include "model/LoadError.h"

namespace diaphane {

void LoadOptions::report(double fraction, const std::string& file) const {
  if (progress && !progress(std::clamp(fraction, 0.0, 1.0))) {
    throw LoadError(Diagnostic::of<DiagnosticCode::Cancelled>(file));
  }
}

unsigned LoadOptions::threadCount() const {
  if (threads > 0) return threads;
  return std::max(1U, std::thread::hardware_concurrency());
}

}  // namespace diaphane
