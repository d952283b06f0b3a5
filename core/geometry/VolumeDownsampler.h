#pragma once
// Reduces a volume to fewer voxels for a GPU that cannot hold it (a 3D texture limit or a memory
// budget), keeping its patient geometry exact: the box around the whole voxels (index -0.5 to
// dims - 0.5) stays where it was, and the voxels grow to fill it. Each new voxel is the average
// of the old voxels it covers, weighted by how much of each it covers (a box filter, separable
// over the axes), so an odd or non-integer reduction keeps the mean value of every region.
#include <cstdint>
#include <glm/glm.hpp>

#include "model/Volume.h"

namespace diaphane {

class VolumeDownsampler {
 public:
  // The largest dimensions, at most `maxDimension` on each axis and, when `maxVoxels` > 0, at most
  // that many voxels in all, that keep the aspect of the reduction as even as the limits allow.
  // Equal to volume's own when it fits.
  [[nodiscard]] static glm::ivec3 fittingDimensions(glm::ivec3 dimensions, int maxDimension,
                                                    std::uint64_t maxVoxels);
  // The volume resampled to `dimensions` (each at least 1 and at most the volume's own).
  [[nodiscard]] static Volume downsample(const Volume& volume, glm::ivec3 dimensions);
  // The index->patient matrix of `dimensions` voxels over the same box as `volume`.
  [[nodiscard]] static glm::dmat4 indexToPatient(const Volume& volume, glm::ivec3 dimensions);
};

}  // namespace diaphane
