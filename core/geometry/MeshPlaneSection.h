#pragma once
// Where a mesh's triangles cross a slice plane: line segments in the plane's 2D coordinates,
// unordered, one per crossed triangle.
//
// A vertex exactly on the plane counts as lying on its positive side (as if the plane were moved
// an infinitesimal distance towards -normal). Every edge is then crossed at most once and each
// crossing point is shared by exactly the two triangles of that edge, so a closed mesh gives
// closed outlines with neither duplicate segments nor gaps; crossings that collapse onto a single
// on-plane vertex give zero-length segments, which are dropped.
#include <glm/glm.hpp>
#include <vector>

#include "geometry/SlicePlane.h"
#include "model/Mesh.h"

namespace diaphane {

class MeshPlaneSection {
 public:
  struct Segment {
    glm::dvec2 a;
    glm::dvec2 b;
  };

  // `meshBounds` (optional, e.g. cached by the caller) lets a mesh that the plane misses be
  // skipped without touching its vertices.
  [[nodiscard]] static std::vector<Segment> compute(const Mesh& mesh, const SlicePlane& plane,
                                                    const Bounds* meshBounds = nullptr);

 private:
  [[nodiscard]] static bool planeMisses(const Bounds& box, const SlicePlane& plane);
};

}  // namespace diaphane
