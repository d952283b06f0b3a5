#include "io/mesh/MeshPrecheckFailure.h"

#include "model/LoadError.h"
#include "util/ByteSize.h"

namespace diaphane {

void MeshPrecheckFailure::malformed(const std::string& path, const std::string& reason) {
  throw LoadError(Diagnostic::of<DiagnosticCode::Malformed>(path, {"reason", reason}));
}

void MeshPrecheckFailure::truncated(const std::string& path, const std::string& what,
                                    std::uint64_t expected, std::uint64_t actual) {
  throw LoadError(Diagnostic::of<DiagnosticCode::Truncated>(path, {"what", what},
                                                            {"expected", ByteSize::text(expected)},
                                                            {"actual", ByteSize::text(actual)}));
}

}  // namespace diaphane
