#pragma once
// Samples a Volume on a slice plane in patient space, so oblique, flipped and sheared volumes
// show the way the patient lies. Values are trilinear interpolations of the stored voxels (HU for
// CT); a point outside the volume's box of whole voxels reads as NaN. Inside that box but beyond
// the outermost voxel centres the edge voxels extend (no fading at the border).
#include <cstdint>
#include <optional>

#include "geometry/PlaneRect.h"
#include "geometry/SliceImage.h"
#include "geometry/SlicePlane.h"
#include "geometry/SliceRange.h"
#include "model/Mesh.h"
#include "model/Volume.h"

namespace diaphane {

class SliceReformatter {
 public:
  // Keeps a reference: the volume must outlive the reformatter.
  explicit SliceReformatter(const Volume& volume);

  // The smallest voxel spacing: the finest pixel that still adds detail.
  [[nodiscard]] double defaultPixelSize() const;
  // The patient-space box around the whole voxels (corners at index -0.5 and dims - 0.5).
  [[nodiscard]] Bounds volumeBox() const;

  // The slice over the plane's extent of the volume box. `pixelSize` <= 0 takes the default.
  [[nodiscard]] SliceImage reformat(const SlicePlane& plane, double pixelSize = 0.0) const;
  // The slice over `area`, pixel centres from area.min + pixelSize / 2.
  [[nodiscard]] SliceImage reformat(const SlicePlane& plane, const PlaneRect& area,
                                    double pixelSize) const;

  // Trilinear value at a patient point; NaN outside the volume.
  [[nodiscard]] double sample(const glm::dvec3& patient) const;
  // The stored value of the voxel containing a patient point (what a readout shows).
  [[nodiscard]] std::optional<std::int16_t> voxelValue(const glm::dvec3& patient) const;

  // Distance along `normal` (unit) between neighbouring slices: the spacing of the index axis
  // most aligned with the normal, projected on the normal. Equals the slice spacing for
  // axis-aligned and gantry-tilted volumes.
  [[nodiscard]] double sliceStep(const glm::dvec3& normal) const;
  // The plane positions across the voxel centres along `normal`, one step apart.
  [[nodiscard]] SliceRange sliceRange(const glm::dvec3& normal) const;

 private:
  [[nodiscard]] bool insideBox(const glm::dvec3& index) const;
  [[nodiscard]] float interpolate(const glm::dvec3& index) const;
  void fillRow(const glm::dvec3& start, const glm::dvec3& step, int count, float* row) const;

  const Volume& volume_;
  glm::dmat4 patientToIndex_;
  glm::dvec3 upper_;  // dims - 1 as doubles
};

}  // namespace diaphane
