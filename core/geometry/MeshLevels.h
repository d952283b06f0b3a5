#pragma once
// Levels of detail for meshes: a few coarser versions of a closed mesh, each a quarter of the
// triangles of the one before, made by our quadric decimation (which keeps a closed,
// consistently oriented surface so). Each level carries how far its surface lies from the full
// mesh, measured (SurfaceDistance::between: the largest distance either way, sampled at the
// vertices of both and inside the level's triangles). A frame then draws, per
// segment, the coarsest level whose error it cannot show: less than a given part of a pixel at
// the segment's nearest distance.
#include <cstddef>
#include <span>
#include <vector>

#include "model/Case.h"
#include "model/MeshLevel.h"

namespace diaphane {

class MeshLevels {
 public:
  static constexpr double kTrianglesKept = 0.25;        // each level against the one before
  static constexpr std::size_t kFewestTriangles = 256;  // no level smaller than this
  static constexpr int kMostLevels = 4;

  // The coarser levels of `full`; none when it is not closed and consistently oriented, or is
  // too small to thin.
  [[nodiscard]] static std::vector<MeshLevel> build(const Mesh& full);
  // Builds the levels of every segment of `shown`, the segments spread over `threads`.
  static void buildFor(Case& shown, unsigned threads);
  // The level to draw (0: the full mesh, i: the level of errorsMm[i - 1], the coarser levels'
  // errors finest first): the coarsest whose error is at most `maxPixels` pixels of
  // `pixelSizeMm`. `maxPixels` 0 always takes the full mesh.
  [[nodiscard]] static std::size_t choose(std::span<const double> errorsMm, double pixelSizeMm,
                                          double maxPixels);
};

}  // namespace diaphane
