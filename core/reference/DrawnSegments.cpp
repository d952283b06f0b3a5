#include "reference/DrawnSegments.h"

namespace diaphane::reference {

std::vector<bool> drawnSegments(const Case& shownCase, const VisualState& state) {
  const auto& segments = shownCase.segments;
  std::vector<bool> drawn(segments.size(), false);
  for (std::size_t i = 0; i < segments.size() && i < state.segments.size(); ++i) {
    drawn[i] = usesMeshes(state.renderMode) && segments[i].mesh && state.segments[i].visible &&
               state.segments[i].opacity > 0.0F;
  }
  return drawn;
}

}  // namespace diaphane::reference
