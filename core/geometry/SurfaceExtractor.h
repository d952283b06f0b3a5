#pragma once
// Closed surface mesh of one label of a label map (or of a binary mask), in patient LPS mm.
// Pipeline: binary mask of the label's bounding box, padded by one empty voxel so the surface
// closes -> MarchingTetrahedra (index space) -> index->patient -> WindowedSincSmoother, then
// each connected component moved along its normals to the unsmoothed volume (islands of a few
// voxels stay unsmoothed) -> QuadricDecimator -> normals. Each step keeps the surface watertight
// and outward oriented.
#include "geometry/VoxelBox.h"
#include "model/Mesh.h"
#include "model/Volume.h"

namespace diaphane {

struct SurfaceOptions {
  int smoothingIterations = 15;          // windowed sinc filter degree; 0 = no smoothing
  double smoothingPassBand = 0.1;        // k_PB, as in VTK's vtkWindowedSincPolyDataFilter
  double decimateTargetReduction = 0.5;  // fraction of triangles removed; 0 = none
};

class SurfaceExtractor {
 public:
  // Surface of the voxels whose value equals `label`; label 0 means "any non-zero voxel" (binary
  // masks). Returns an empty mesh when no voxel matches.
  static Mesh extract(const Volume& labels, int label, const SurfaceOptions& options = {});
  // The same, restricted to `box` (which must contain every voxel of the label), for callers
  // that found all label extents in one pass.
  static Mesh extract(const Volume& labels, int label, const VoxelBox& box,
                      const SurfaceOptions& options);
  // Inclusive voxel extent of `label` (0: any non-zero).
  static VoxelBox labelBox(const Volume& labels, int label);
};

}  // namespace diaphane
