#include "geometry/SlicePlane.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace diaphane {

namespace {

struct ScreenFrame {
  glm::dvec3 right;
  glm::dvec3 down;
};

ScreenFrame frameOf(SliceOrientation orientation) {
  switch (orientation) {
    case SliceOrientation::Axial: return {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}};
    case SliceOrientation::Coronal: return {{1.0, 0.0, 0.0}, {0.0, 0.0, -1.0}};
    case SliceOrientation::Sagittal: return {{0.0, 1.0, 0.0}, {0.0, 0.0, -1.0}};
  }
  return {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}};
}

int dominantAxis(const glm::dvec3& v) {
  const glm::dvec3 a = glm::abs(v);
  if (a.x >= a.y && a.x >= a.z) return 0;
  return a.y >= a.z ? 1 : 2;
}

}  // namespace

SlicePlane::SlicePlane(SliceOrientation orientation, const glm::dvec3& through)
    : orientation_(orientation) {
  const ScreenFrame frame = frameOf(orientation);
  right_ = frame.right;
  down_ = frame.down;
  normal_ = glm::cross(right_, down_);
  passThrough(through);
}

int SlicePlane::normalAxis() const { return dominantAxis(normal_); }

double SlicePlane::signedDistance(const glm::dvec3& patient) const {
  return glm::dot(normal_, patient) - position_;
}

glm::dvec2 SlicePlane::toPlane(const glm::dvec3& patient) const {
  return {glm::dot(right_, patient), glm::dot(down_, patient)};
}

glm::dvec3 SlicePlane::toPatient(const glm::dvec2& plane) const {
  return right_ * plane.x + down_ * plane.y + normal_ * position_;
}

PlaneRect SlicePlane::extent(const Bounds& box) const {
  PlaneRect rect;
  if (box.empty) return rect;
  rect.min = glm::dvec2(std::numeric_limits<double>::infinity());
  rect.max = glm::dvec2(-std::numeric_limits<double>::infinity());
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 point((corner & 1) != 0 ? box.max.x : box.min.x,
                           (corner & 2) != 0 ? box.max.y : box.min.y,
                           (corner & 4) != 0 ? box.max.z : box.min.z);
    const glm::dvec2 projected = toPlane(point);
    rect.min = glm::min(rect.min, projected);
    rect.max = glm::max(rect.max, projected);
  }
  return rect;
}

std::string SlicePlane::edgeLetter(ScreenEdge edge) const {
  switch (edge) {
    case ScreenEdge::Left: return directionLetter(-right_);
    case ScreenEdge::Right: return directionLetter(right_);
    case ScreenEdge::Top: return directionLetter(-down_);
    case ScreenEdge::Bottom: return directionLetter(down_);
  }
  return {};
}

std::string SlicePlane::directionLetter(const glm::dvec3& direction) {
  static constexpr const char* kPositive[] = {"L", "P", "S"};
  static constexpr const char* kNegative[] = {"R", "A", "I"};
  const int axis = dominantAxis(direction);
  const auto index = static_cast<std::size_t>(axis);
  return direction[axis] >= 0.0 ? kPositive[index] : kNegative[index];
}

}  // namespace diaphane
