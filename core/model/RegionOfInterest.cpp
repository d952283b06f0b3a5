#include "model/RegionOfInterest.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>

namespace diaphane {

glm::dmat4 RegionOfInterest::patientToUnit() const {
  glm::dmat4 unitToPatient = glm::translate(glm::dmat4(1.0), center);
  unitToPatient = glm::rotate(unitToPatient, glm::radians(rotationDegrees.z), {0.0, 0.0, 1.0});
  unitToPatient = glm::rotate(unitToPatient, glm::radians(rotationDegrees.y), {0.0, 1.0, 0.0});
  unitToPatient = glm::rotate(unitToPatient, glm::radians(rotationDegrees.x), {1.0, 0.0, 0.0});
  unitToPatient = glm::scale(unitToPatient, halfSize);
  return glm::inverse(unitToPatient);
}

// The box's corners in the region's unit frame bound it there (the map is affine); the ball
// lies inside the unit cube, so one test serves both shapes.
bool RegionOfInterest::mayOverlap(const Bounds& box) const {
  if (box.empty) return false;
  constexpr double kMargin = 1.0 + 1e-3;
  const glm::dmat4 toUnit = patientToUnit();
  glm::dvec3 low(std::numeric_limits<double>::infinity());
  glm::dvec3 high(-std::numeric_limits<double>::infinity());
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 point((corner & 1) ? box.max.x : box.min.x,
                           (corner & 2) ? box.max.y : box.min.y,
                           (corner & 4) ? box.max.z : box.min.z);
    const glm::dvec3 unit(toUnit * glm::dvec4(point, 1.0));
    low = glm::min(low, unit);
    high = glm::max(high, unit);
  }
  return glm::all(glm::lessThanEqual(low, glm::dvec3(kMargin))) &&
         glm::all(glm::greaterThanEqual(high, glm::dvec3(-kMargin)));
}

const char* roiShapeName(RoiShape shape) { return shape == RoiShape::Sphere ? "sphere" : "box"; }

bool parseRoiShape(const std::string& name, RoiShape& shape) {
  if (name == "box")
    shape = RoiShape::Box;
  else if (name == "sphere")
    shape = RoiShape::Sphere;
  else
    return false;
  return true;
}

}  // namespace diaphane
