#include "model/LoadError.h"

namespace diaphane {

LoadError::LoadError(Diagnostic diagnostic)
    : std::runtime_error(describe(diagnostic)), diagnostic_(std::move(diagnostic)) {}

LoadError::LoadError(DiagnosticCode code, std::string file,
                     std::vector<std::pair<std::string, std::string>> params)
    : LoadError(Diagnostic{Severity::Error, code, std::move(file), std::move(params)}) {}

}  // namespace diaphane
