#include "geometry/MeshVolume.h"

#include <cmath>

#include "geometry/MeshTopology.h"

namespace diaphane {

MeshVolume MeshVolume::of(const Mesh& mesh) {
  if (mesh.triangleCount() == 0) return {Status::Empty, 0.0, false};
  const double signedVolume = mesh.signedVolume();
  if (!std::isfinite(signedVolume)) return {Status::NotFinite, 0.0, false};
  // An open surface's divergence sum depends on where the origin is: no volume at all.
  if (!MeshTopology::analyse(mesh).watertight()) return {Status::OpenSurface, 0.0, false};
  const Bounds box = mesh.bounds();
  const glm::dvec3 size = box.max - box.min;
  constexpr double kRounding = 1e-9;  // relative: a box's own sum may exceed it by rounding
  if (std::abs(signedVolume) > size.x * size.y * size.z * (1.0 + kRounding)) {
    return {Status::Folded, 0.0, false};
  }
  return {Status::Measured, std::abs(signedVolume), signedVolume < 0.0};
}

const char* MeshVolume::statusName() const {
  switch (status_) {
    case Status::Measured: return "measured";
    case Status::Empty: return "empty";
    case Status::OpenSurface: return "open-surface";
    case Status::NotFinite: return "not-finite";
    case Status::Folded: return "folded";
  }
  return "not-finite";
}

}  // namespace diaphane
