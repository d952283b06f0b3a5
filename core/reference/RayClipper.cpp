#include "reference/RayClipper.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace diaphane::reference {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

glm::dvec3 transformPoint(const glm::dmat4& matrix, const glm::dvec3& point) {
  return glm::dvec3(matrix * glm::dvec4(point, 1.0));
}

glm::dvec3 transformVector(const glm::dmat4& matrix, const glm::dvec3& vector) {
  return glm::dvec3(matrix * glm::dvec4(vector, 0.0));
}

}  // namespace

RayInterval RayClipper::box(const glm::dvec3& origin, const glm::dvec3& direction,
                            const glm::dvec3& low, const glm::dvec3& high) {
  RayInterval interval{-kInfinity, kInfinity};
  for (int axis = 0; axis < 3; ++axis) {
    if (direction[axis] == 0.0) {
      if (origin[axis] < low[axis] || origin[axis] > high[axis]) return {};
      continue;
    }
    const double a = (low[axis] - origin[axis]) / direction[axis];
    const double b = (high[axis] - origin[axis]) / direction[axis];
    interval.enter = std::max(interval.enter, std::min(a, b));
    interval.exit = std::min(interval.exit, std::max(a, b));
  }
  return interval;
}

RayInterval RayClipper::unitBall(const glm::dvec3& origin, const glm::dvec3& direction) {
  const double a = glm::dot(direction, direction);
  const double b = glm::dot(origin, direction);
  const double c = glm::dot(origin, origin) - 1.0;
  const double discriminant = b * b - a * c;
  if (!(discriminant > 0.0) || a == 0.0) return {};
  const double root = std::sqrt(discriminant);
  return {(-b - root) / a, (-b + root) / a};
}

RayInterval RayClipper::volumeBox(const PixelRay& ray, const glm::dmat4& patientToIndex,
                                  glm::ivec3 dimensions) {
  return box(transformPoint(patientToIndex, ray.origin),
             transformVector(patientToIndex, ray.direction), glm::dvec3(-0.5),
             glm::dvec3(dimensions) - 0.5);
}

RayInterval RayClipper::roi(const PixelRay& ray, const RegionOfInterest& region) {
  if (!region.enabled) return {-kInfinity, kInfinity};
  const glm::dmat4 toUnit = region.patientToUnit();
  const glm::dvec3 origin = transformPoint(toUnit, ray.origin);
  const glm::dvec3 direction = transformVector(toUnit, ray.direction);
  return region.shape == RoiShape::Box ? box(origin, direction, glm::dvec3(-1.0), glm::dvec3(1.0))
                                       : unitBall(origin, direction);
}

bool RayClipper::insideRoi(const glm::dvec3& patient, const RegionOfInterest& region) {
  if (!region.enabled) return true;
  const glm::dvec3 unit = transformPoint(region.patientToUnit(), patient);
  if (region.shape == RoiShape::Box) {
    return std::abs(unit.x) <= 1.0 && std::abs(unit.y) <= 1.0 && std::abs(unit.z) <= 1.0;
  }
  return glm::dot(unit, unit) <= 1.0;
}

RayInterval RayClipper::intersect(RayInterval a, RayInterval b) {
  return {std::max(a.enter, b.enter), std::min(a.exit, b.exit)};
}

}  // namespace diaphane::reference
