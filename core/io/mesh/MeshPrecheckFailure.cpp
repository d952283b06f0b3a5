#include "io/mesh/MeshPrecheckFailure.h"

#include "model/LoadError.h"

namespace diaphane {

void MeshPrecheckFailure::malformed(const std::string& path, const std::string& reason) {
  throw LoadError(DiagnosticCode::Malformed, path, {{"reason", reason}});
}

void MeshPrecheckFailure::truncated(const std::string& path, const std::string& what, std::uint64_t expected,
                                    std::uint64_t actual) {
  throw LoadError(DiagnosticCode::Truncated, path,
                  {{"what", what}, {"expected", std::to_string(expected)}, {"actual", std::to_string(actual)}});
}

}  // namespace diaphane
