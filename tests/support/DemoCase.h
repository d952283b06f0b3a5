#pragma once
// The bundled demo case (data/demo), loaded as the app loads it, with its segment appearances
// synced, for tests that render or drive it.
#include "model/Case.h"

namespace diaphane::test {

[[nodiscard]] Case openDemoCase();

}  // namespace diaphane::test
