#pragma once
// A scalar image in patient space: int16 values (HU for CT) on a regular index grid, with the
// index->patient LPS millimetre matrix. The matrix may be sheared (gantry tilt).
// Voxel (i, j, k) is stored at i + nx * (j + ny * k); index (0,0,0) is the centre of the first
// voxel.
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

#include "model/VolumeInfo.h"

namespace diaphane {

class Volume {
 public:
  Volume() = default;
  Volume(glm::ivec3 dimensions, const glm::dmat4& indexToPatient, std::vector<std::int16_t> voxels);

  [[nodiscard]] glm::ivec3 dimensions() const { return dimensions_; }
  [[nodiscard]] std::size_t voxelCount() const { return voxels_.size(); }
  [[nodiscard]] const glm::dmat4& indexToPatient() const { return indexToPatient_; }
  [[nodiscard]] glm::dmat4 patientToIndex() const { return glm::inverse(indexToPatient_); }
  // Length of each index axis in millimetres (column norms of the matrix).
  [[nodiscard]] glm::dvec3 spacing() const;
  // Patient position of a (fractional) index.
  [[nodiscard]] glm::dvec3 toPatient(const glm::dvec3& index) const;

  [[nodiscard]] std::span<const std::int16_t> voxels() const { return voxels_; }
  [[nodiscard]] std::span<std::int16_t> voxels() { return voxels_; }
  [[nodiscard]] std::int16_t at(int i, int j, int k) const;

  // Smallest and largest stored value; {0, 0} for an empty volume.
  [[nodiscard]] std::pair<std::int16_t, std::int16_t> valueRange() const;

  VolumeInfo info;

 private:
  glm::ivec3 dimensions_{0};
  glm::dmat4 indexToPatient_{1.0};
  std::vector<std::int16_t> voxels_;
};

}  // namespace diaphane
