#pragma once
// The region of interest: a box or an ellipsoid ("sphere") with its own position, half-size and
// rotation, in patient LPS millimetres. It clips the volume and, as an option, the meshes.
#include <glm/glm.hpp>
#include <string>

#include "model/Mesh.h"

namespace diaphane {

enum class RoiShape { Box, Sphere };

struct RegionOfInterest {
  bool enabled = false;
  RoiShape shape = RoiShape::Box;
  glm::dvec3 center{0.0};
  glm::dvec3 halfSize{50.0};
  glm::dvec3 rotationDegrees{0.0};  // about x, then y, then z (patient axes)
  bool clipMeshes = false;
  bool operator==(const RegionOfInterest&) const = default;

  // Patient -> ROI frame, where the region is the unit cube [-1, 1]^3 or the unit ball.
  [[nodiscard]] glm::dmat4 patientToUnit() const;
  // False only when no point of `box` (patient mm) can be inside the region: conservative, with
  // a margin of 1e-3 of the region's size for the GPU's float positions.
  [[nodiscard]] bool mayOverlap(const Bounds& box) const;
};

[[nodiscard]] const char* roiShapeName(RoiShape shape);
[[nodiscard]] bool parseRoiShape(const std::string& name, RoiShape& shape);

}  // namespace diaphane
