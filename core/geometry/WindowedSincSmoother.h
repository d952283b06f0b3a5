#pragma once
// Low-pass surface smoothing by a windowed sinc filter of the mesh Laplacian (Taubin, Zhang and
// Golub, "Optimal surface smoothing as filter design", IBM RC-20404, 1996). It removes the voxel
// staircase (high frequencies) while passing the shape (low frequencies) almost unchanged, so the
// enclosed volume is kept, unlike plain Laplacian smoothing, and with a sharper cut-off than
// Taubin's lambda/mu pairs for the same number of iterations. Same parameters as VTK's
// vtkWindowedSincPolyDataFilter: pass band k_PB in (0, 2), one Laplacian product per iteration.
#include "geometry/TriangleSurface.h"

namespace diaphane {

struct SmoothingParameters {
  int iterations = 15;    // polynomial degree of the filter; 0 = none
  double passBand = 0.1;  // k_PB: Laplacian frequencies below it pass
};

class WindowedSincSmoother {
 public:
  static void smooth(TriangleSurface& surface, const SmoothingParameters& parameters);
};

}  // namespace diaphane
