#include "model/Diagnostics.h"

#include <algorithm>

namespace diaphane {

void Diagnostics::add(Diagnostic diagnostic) {
  const std::lock_guard lock(mutex_);
  items_.push_back(std::move(diagnostic));
}

void Diagnostics::warn(Diagnostic diagnostic) {
  diagnostic.severity = Severity::Warning;
  add(std::move(diagnostic));
}

void Diagnostics::inform(Diagnostic diagnostic) {
  diagnostic.severity = Severity::Info;
  add(std::move(diagnostic));
}

void Diagnostics::append(const Diagnostics& other) {
  for (auto& item : other.items()) add(item);
}

std::vector<Diagnostic> Diagnostics::items() const {
  const std::lock_guard lock(mutex_);
  return items_;
}

bool Diagnostics::has(DiagnosticCode code) const {
  const std::lock_guard lock(mutex_);
  return std::any_of(items_.begin(), items_.end(),
                     [code](const Diagnostic& d) { return d.code == code; });
}

bool Diagnostics::empty() const {
  const std::lock_guard lock(mutex_);
  return items_.empty();
}

std::size_t Diagnostics::size() const {
  const std::lock_guard lock(mutex_);
  return items_.size();
}

}  // namespace diaphane
