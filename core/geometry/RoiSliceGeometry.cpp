#include "geometry/RoiSliceGeometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace diaphane {

namespace {

// An axis this close to perpendicular to the normal gets handles: dragging it in the plane
// still moves its face roughly with the cursor.
constexpr double kInPlaneCosine = 0.2;

glm::dvec3 unitCorner(int corner) {
  return {(corner & 1) != 0 ? 1.0 : -1.0, (corner & 2) != 0 ? 1.0 : -1.0,
          (corner & 4) != 0 ? 1.0 : -1.0};
}

void sortAroundCentroid(std::vector<glm::dvec2>& points) {
  glm::dvec2 centroid(0.0);
  for (const glm::dvec2& p : points) centroid += p;
  centroid /= static_cast<double>(points.size());
  std::sort(points.begin(), points.end(), [&centroid](const glm::dvec2& a, const glm::dvec2& b) {
    return std::atan2(a.y - centroid.y, a.x - centroid.x) <
           std::atan2(b.y - centroid.y, b.x - centroid.x);
  });
}

void appendUnlessNear(std::vector<glm::dvec2>& points, const glm::dvec2& point) {
  for (const glm::dvec2& p : points) {
    if (glm::length(p - point) < 1e-9) return;
  }
  points.push_back(point);
}

}  // namespace

std::vector<glm::dvec2> RoiSliceGeometry::outline(const RegionOfInterest& roi,
                                                  const SlicePlane& plane, int ellipseSamples) {
  const glm::dmat4 patientToUnit = roi.patientToUnit();
  if (roi.shape == RoiShape::Sphere) return ellipseOutline(patientToUnit, plane, ellipseSamples);
  return boxOutline(glm::inverse(patientToUnit), plane);
}

// The section of a convex box is the convex polygon through the crossings of its 12 edges.
std::vector<glm::dvec2> RoiSliceGeometry::boxOutline(const glm::dmat4& unitToPatient,
                                                     const SlicePlane& plane) {
  std::vector<glm::dvec2> points;
  for (int from = 0; from < 8; ++from) {
    for (int bit = 1; bit < 8; bit <<= 1) {
      if ((from & bit) != 0) continue;
      const glm::dvec3 a(unitToPatient * glm::dvec4(unitCorner(from), 1.0));
      const glm::dvec3 b(unitToPatient * glm::dvec4(unitCorner(from | bit), 1.0));
      const double da = plane.signedDistance(a);
      const double db = plane.signedDistance(b);
      if ((da >= 0.0) == (db >= 0.0)) continue;
      appendUnlessNear(points, plane.toPlane(a + (b - a) * (da / (da - db))));
    }
  }
  if (points.size() < 3) return {};
  sortAroundCentroid(points);
  return points;
}

// In plane coordinates w the unit-space point is q0 + W w, so |q|^2 = 1 is the conic
// w'Gw + 2g'w + c = 1 with G = W'W: an ellipse around -G^-1 g.
std::vector<glm::dvec2> RoiSliceGeometry::ellipseOutline(const glm::dmat4& patientToUnit,
                                                         const SlicePlane& plane, int samples) {
  const glm::dmat3 linear(patientToUnit);
  const glm::dvec3 q0(patientToUnit * glm::dvec4(plane.toPatient({0.0, 0.0}), 1.0));
  const glm::dvec3 a = linear * plane.right();
  const glm::dvec3 b = linear * plane.down();
  const glm::dmat2 gram(glm::dot(a, a), glm::dot(a, b), glm::dot(a, b), glm::dot(b, b));
  const glm::dvec2 g(glm::dot(q0, a), glm::dot(q0, b));
  const glm::dmat2 inverse = glm::inverse(gram);
  const glm::dvec2 centre = -(inverse * g);
  const double k = 1.0 - glm::dot(q0, q0) + glm::dot(g, inverse * g);
  if (!(k > 0.0) || samples < 3) return {};
  std::vector<glm::dvec2> points;
  points.reserve(static_cast<std::size_t>(samples));
  for (int s = 0; s < samples; ++s) {
    const double angle = 2.0 * std::numbers::pi * s / samples;
    const glm::dvec2 direction(std::cos(angle), std::sin(angle));
    points.push_back(centre + direction * std::sqrt(k / glm::dot(direction, gram * direction)));
  }
  return points;
}

glm::dvec3 RoiSliceGeometry::axisDirection(const RegionOfInterest& roi, int axis) {
  const glm::dmat4 unitToPatient = glm::inverse(roi.patientToUnit());
  return glm::normalize(glm::dvec3(unitToPatient[axis]));
}

std::vector<RoiSliceGeometry::Handle> RoiSliceGeometry::handles(const RegionOfInterest& roi,
                                                                const SlicePlane& plane) {
  std::vector<Handle> result;
  if (outline(roi, plane, 8).empty()) return result;
  const auto onPlane = [&plane](const glm::dvec3& p) { return plane.toPatient(plane.toPlane(p)); };
  result.push_back({Handle::Kind::Centre, 0, 1, onPlane(roi.center)});
  for (int axis = 0; axis < 3; ++axis) {
    const glm::dvec3 direction = axisDirection(roi, axis);
    if (std::abs(glm::dot(direction, plane.normal())) > kInPlaneCosine) continue;
    for (const int side : {-1, 1}) {
      const glm::dvec3 face = roi.center + direction * (side * roi.halfSize[axis]);
      result.push_back({Handle::Kind::Face, axis, side, onPlane(face)});
    }
  }
  return result;
}

RegionOfInterest RoiSliceGeometry::dragged(const RegionOfInterest& start, const Handle& handle,
                                           const glm::dvec3& delta) {
  RegionOfInterest roi = start;
  if (handle.kind == Handle::Kind::Centre) {
    roi.center += delta;
    return roi;
  }
  const glm::dvec3 direction = axisDirection(start, handle.axis);
  const double side = handle.side;
  const double along = glm::dot(delta, direction);
  const double extent = std::max(kMinimumSize, 2.0 * start.halfSize[handle.axis] + side * along);
  const glm::dvec3 opposite = start.center - direction * (side * start.halfSize[handle.axis]);
  roi.halfSize[handle.axis] = extent / 2.0;
  roi.center = opposite + direction * (side * extent / 2.0);
  return roi;
}

}  // namespace diaphane
