#include "model/LoadError.h"

namespace diaphane {

LoadError::LoadError(Diagnostic diagnostic)
    : std::runtime_error(describe(diagnostic)), diagnostic_(std::move(diagnostic)) {}

}  // namespace diaphane
