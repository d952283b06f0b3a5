#pragma once
// The test oracle for mesh crossings: every triangle of every drawn segment, with a formula of
// its own (the plane of the triangle, then barycentric coordinates from sub-triangle areas; not
// the Moller-Trumbore of TriangleBvh), no acceleration structure. One crossing per segment and
// depth, sorted by depth.
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "model/Mesh.h"
#include "reference/PixelRay.h"

namespace diaphane::test {

struct Crossing {
  double t = 0.0;
  std::uint32_t segment = 0;
  glm::dvec3 normal{0.0};  // interpolated vertex normal
  glm::dvec3 point{0.0};
};

// `meshes[i]` may be null. `ambiguous` is set when a candidate lies within 1e-9 (barycentric) of
// a triangle's edge or within 1e-9 mm of the [tMin, tMax] ends: there the oracle and the BVH may
// round their inclusive tests differently, so callers skip such rays.
[[nodiscard]] std::vector<Crossing> bruteForceCrossings(const std::vector<const Mesh*>& meshes,
                                                        const std::vector<bool>& drawn,
                                                        const reference::PixelRay& ray, double tMin,
                                                        double tMax, bool& ambiguous);

}  // namespace diaphane::test
