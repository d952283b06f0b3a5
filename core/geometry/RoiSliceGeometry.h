#pragma once
// The region of interest as a slice view shows and edits it: the outline where a slice plane
// cuts the box or ellipsoid (any rotation), the drag handles in that plane, and the region after
// a handle has been dragged.
#include <glm/glm.hpp>
#include <vector>

#include "geometry/SlicePlane.h"
#include "model/RegionOfInterest.h"

namespace diaphane {

class RoiSliceGeometry {
 public:
  struct Handle {
    enum class Kind { Centre, Face };
    Kind kind = Kind::Centre;
    int axis = 0;             // Face: the ROI axis (0..2) the handle resizes
    int side = 1;             // Face: +1 or -1 along that axis
    glm::dvec3 patient{0.0};  // where it is drawn: projected onto the plane
  };

  // The closed outline in the plane's 2D coordinates (the last point joins the first); empty
  // when the plane misses the region. The ellipse of a sphere is sampled at `ellipseSamples`.
  [[nodiscard]] static std::vector<glm::dvec2> outline(const RegionOfInterest& roi,
                                                       const SlicePlane& plane,
                                                       int ellipseSamples = 96);
  // The centre, then the two face centres of each ROI axis that lies (nearly) in the plane.
  [[nodiscard]] static std::vector<Handle> handles(const RegionOfInterest& roi,
                                                   const SlicePlane& plane);
  // The region after dragging `handle` by `delta` (patient mm, in the plane) from `start`: the
  // centre moves with it; a face follows it while the opposite face stays put.
  [[nodiscard]] static RegionOfInterest dragged(const RegionOfInterest& start, const Handle& handle,
                                                const glm::dvec3& delta);

  // No face comes closer than this to its opposite (mm).
  static constexpr double kMinimumSize = 1.0;

 private:
  [[nodiscard]] static std::vector<glm::dvec2> boxOutline(const glm::dmat4& unitToPatient,
                                                          const SlicePlane& plane);
  [[nodiscard]] static std::vector<glm::dvec2> ellipseOutline(const glm::dmat4& patientToUnit,
                                                              const SlicePlane& plane, int samples);
  // Unit direction of ROI axis `axis` in patient space.
  [[nodiscard]] static glm::dvec3 axisDirection(const RegionOfInterest& roi, int axis);
};

}  // namespace diaphane
