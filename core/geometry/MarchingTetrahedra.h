#pragma once
// Surface of a binary mask by marching tetrahedra on the Kuhn (Freudenthal) subdivision of each
// grid cell. Unlike table-driven marching cubes it has no ambiguous cases, so the result is
// always a closed 2-manifold when the mask's outer layer is empty, with no lookup table to trust.
// Vertices sit at edge midpoints (the 0.5 level of a 0/1 field), triangles face outward.
#include <cstdint>
#include <glm/glm.hpp>
#include <span>

#include "geometry/TriangleSurface.h"

namespace diaphane {

class MarchingTetrahedra {
 public:
  // mask: dims.x * dims.y * dims.z bytes, x fastest, non-zero = inside; its outermost layer must
  // be zero for a closed result. Positions are mask indices plus `origin`.
  static TriangleSurface extract(std::span<const std::uint8_t> mask, glm::ivec3 dims,
                                 glm::dvec3 origin);
};

}  // namespace diaphane
