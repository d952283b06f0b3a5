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

struct DecimationResult {
  // An estimate of how far the surface moved, in its units: over every collapse, the square
  // root of the sum of squared distances from the new vertex to the planes of the original
  // triangles it stands for (each counted once, not weighted by area). It bounds the new
  // vertices' distance to each of those planes.
  double maxDistance = 0.0;
};

class QuadricDecimator {
 public:
  // The input must be a closed, consistently oriented manifold (as MarchingTetrahedra produces).
  static DecimationResult decimate(TriangleSurface& surface,
                                   const DecimationParameters& parameters);
};

}  // namespace diaphane
