#pragma once
// A coarser version of a segment's mesh, for frames that cannot tell it from the full one: the
// mesh and how far its surface lies from the full mesh's (mm, measured at samples of both; see
// geometry/MeshLevels).
#include <memory>

#include "model/Mesh.h"

namespace diaphane {

struct MeshLevel {
  std::shared_ptr<const Mesh> mesh;
  double errorMm = 0.0;
};

}  // namespace diaphane
