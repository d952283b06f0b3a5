#pragma once
// Where a ray is inside the volume box and the region of interest. Both are convex, and an
// affine map keeps the ray parameter, so each is intersected in its own frame (index space for
// the volume, the ROI's unit frame for the ROI) and the t intervals are intersected.
#include <glm/glm.hpp>

#include "model/RegionOfInterest.h"
#include "reference/PixelRay.h"

namespace diaphane::reference {

struct RayInterval {
  double enter = 0.0;
  double exit = -1.0;
  [[nodiscard]] bool empty() const { return !(exit > enter); }
};

class RayClipper {
 public:
  // The volume box runs over whole voxels, [-0.5, n - 0.5] in index space.
  [[nodiscard]] static RayInterval volumeBox(const PixelRay& ray, const glm::dmat4& patientToIndex,
                                             glm::ivec3 dimensions);
  // The whole ray when the ROI is off.
  [[nodiscard]] static RayInterval roi(const PixelRay& ray, const RegionOfInterest& roi);
  [[nodiscard]] static bool insideRoi(const glm::dvec3& patient, const RegionOfInterest& roi);
  [[nodiscard]] static RayInterval intersect(RayInterval a, RayInterval b);

 private:
  [[nodiscard]] static RayInterval box(const glm::dvec3& origin, const glm::dvec3& direction,
                                       const glm::dvec3& low, const glm::dvec3& high);
  [[nodiscard]] static RayInterval unitBall(const glm::dvec3& origin, const glm::dvec3& direction);
};

}  // namespace diaphane::reference
