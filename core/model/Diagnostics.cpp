#include "model/Diagnostics.h"

#include <algorithm>

namespace diaphane {

void Diagnostics::add(Diagnostic diagnostic) {
  const std::lock_guard lock(mutex_);
  items_.push_back(std::move(diagnostic));
}

void Diagnostics::warn(DiagnosticCode code, std::string file,
                       std::vector<std::pair<std::string, std::string>> params) {
  add(Diagnostic{Severity::Warning, code, std::move(file), std::move(params)});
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
