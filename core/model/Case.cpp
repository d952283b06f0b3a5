#include "model/Case.h"

namespace diaphane {

void Case::syncAppearances() {
  auto& appearances = visualState.segments;
  for (std::size_t i = appearances.size(); i < segments.size(); ++i) {
    appearances.push_back(SegmentAppearance{segments[i].defaultColor, 1.0F, true});
  }
  appearances.resize(segments.size());
}

Bounds Case::sceneBounds() const {
  Bounds bounds;
  if (volume) {
    const glm::dvec3 high = glm::dvec3(volume->dimensions()) - 0.5;
    for (int corner = 0; corner < 8; ++corner) {
      const glm::dvec3 index((corner & 1) != 0 ? high.x : -0.5, (corner & 2) != 0 ? high.y : -0.5,
                             (corner & 4) != 0 ? high.z : -0.5);
      bounds.extend(volume->toPatient(index));
    }
  }
  for (const Segment& segment : segments) {
    if (!segment.mesh) continue;
    const Bounds mesh = segment.mesh->bounds();
    if (mesh.empty) continue;
    bounds.extend(mesh.min);
    bounds.extend(mesh.max);
  }
  return bounds;
}

}  // namespace diaphane
