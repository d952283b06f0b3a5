#pragma once
// Which segments a frame draws: the mode draws meshes, the segment has a surface, and it is
// visible with some opacity. The reference renderer and picking share it, so a click can only
// pick what is on the screen.
#include <vector>

#include "model/Case.h"

namespace diaphane::reference {

[[nodiscard]] std::vector<bool> drawnSegments(const Case& shownCase, const VisualState& state);

}  // namespace diaphane::reference
