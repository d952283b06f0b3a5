#include "model/RegionOfInterest.h"

#include <glm/gtc/matrix_transform.hpp>

namespace diaphane {

glm::dmat4 RegionOfInterest::patientToUnit() const {
  glm::dmat4 unitToPatient = glm::translate(glm::dmat4(1.0), center);
  unitToPatient = glm::rotate(unitToPatient, glm::radians(rotationDegrees.z), {0.0, 0.0, 1.0});
  unitToPatient = glm::rotate(unitToPatient, glm::radians(rotationDegrees.y), {0.0, 1.0, 0.0});
  unitToPatient = glm::rotate(unitToPatient, glm::radians(rotationDegrees.x), {1.0, 0.0, 0.0});
  unitToPatient = glm::scale(unitToPatient, halfSize);
  return glm::inverse(unitToPatient);
}

const char* roiShapeName(RoiShape shape) { return shape == RoiShape::Sphere ? "sphere" : "box"; }

bool parseRoiShape(const std::string& name, RoiShape& shape) {
  if (name == "box") shape = RoiShape::Box;
  else if (name == "sphere") shape = RoiShape::Sphere;
  else return false;
  return true;
}

}  // namespace diaphane
