#include "model/Case.h"

namespace diaphane {

void Case::syncAppearances() {
  auto& appearances = visualState.segments;
  for (std::size_t i = appearances.size(); i < segments.size(); ++i) {
    appearances.push_back(SegmentAppearance{segments[i].defaultColor, 1.0F, true});
  }
  appearances.resize(segments.size());
}

}  // namespace diaphane
