#pragma once
// Edge-collapse decimation with Garland-Heckbert quadric error metrics (SIGGRAPH 1997). Each
// collapse is refused when it would break the closed 2-manifold (the link condition of Dey et al.:
// the two end points share exactly two neighbours) or flip or flatten a triangle, so a watertight,
// consistently oriented input stays watertight and oriented.
#include <limits>

#include "geometry/TriangleSurface.h"

namespace diaphane {

struct DecimationParameters {
  double targetReduction = 0.5;  // fraction of triangles to remove, 0..1
  // Largest quadric error (squared distance, in the surface's units^2) a collapse may cost.
  double maxError = std::numeric_limits<double>::infinity();
};

class QuadricDecimator {
 public:
  // The input must be a closed, consistently oriented manifold (as MarchingTetrahedra produces).
  // How far the surface moved is measured afterwards where it matters
  // (geometry/SurfaceDistance, for the mesh levels).
  static void decimate(TriangleSurface& surface, const DecimationParameters& parameters);
};

}  // namespace diaphane
