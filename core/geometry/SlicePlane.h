#pragma once
// A slice plane in patient LPS space for one of the standard orientations, with its screen frame
// in radiological convention:
//   axial    seen from the feet:         screen right = patient left (+x), down = posterior (+y)
//   coronal  seen from the front:        screen right = patient left (+x), down = inferior (-z)
//   sagittal seen from the patient's left: screen right = posterior (+y),  down = inferior (-z)
// The normal is right x down, so it points into the screen, away from the viewer.
//
// The plane's 2D coordinates are absolute: (dot(p, right), dot(p, down)) in millimetres. They do
// not depend on where in the plane the slice was placed, so outlines cached for one slice
// position stay valid while the crosshair moves within the plane.
#include <glm/glm.hpp>
#include <string>

#include "geometry/PlaneRect.h"
#include "geometry/SliceOrientation.h"
#include "model/Mesh.h"

namespace diaphane {

class SlicePlane {
 public:
  SlicePlane(SliceOrientation orientation, const glm::dvec3& through);

  [[nodiscard]] SliceOrientation orientation() const { return orientation_; }
  [[nodiscard]] const glm::dvec3& normal() const { return normal_; }
  [[nodiscard]] const glm::dvec3& right() const { return right_; }
  [[nodiscard]] const glm::dvec3& down() const { return down_; }
  // The patient axis (0 = x, 1 = y, 2 = z) the normal runs along.
  [[nodiscard]] int normalAxis() const;

  // dot(normal, p) for every point p of the plane, in millimetres.
  [[nodiscard]] double position() const { return position_; }
  void setPosition(double position) { position_ = position; }
  // Moves the plane along its normal so that it passes through `patient`.
  void passThrough(const glm::dvec3& patient) { position_ = glm::dot(normal_, patient); }
  [[nodiscard]] double signedDistance(const glm::dvec3& patient) const;

  // Patient -> plane 2D (orthogonal projection) and back (a point on the plane).
  [[nodiscard]] glm::dvec2 toPlane(const glm::dvec3& patient) const;
  [[nodiscard]] glm::dvec3 toPatient(const glm::dvec2& plane) const;

  // The 2D rectangle covering the projection of `box` onto the plane.
  [[nodiscard]] PlaneRect extent(const Bounds& box) const;

  // The DICOM orientation letter (R, L, A, P, S, I) on an edge of the screen.
  [[nodiscard]] std::string edgeLetter(ScreenEdge edge) const;
  // The letter of the patient direction closest to `direction`: +x "L", +y "P", +z "S".
  [[nodiscard]] static std::string directionLetter(const glm::dvec3& direction);

 private:
  SliceOrientation orientation_;
  glm::dvec3 right_;
  glm::dvec3 down_;
  glm::dvec3 normal_;
  double position_ = 0.0;
};

}  // namespace diaphane
