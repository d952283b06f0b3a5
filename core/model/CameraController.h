#pragma once
// The camera moves of the 3D view as plain maths: pixel deltas of a mouse drag or wheel steps in,
// the moved camera out. The view only turns its events into these calls, so the moves can be
// checked without a window.
// - Orbit turns the eye and the view-up about the focal point: horizontal pixels about the
//   view-up, vertical pixels about the camera's right axis, kDegreesPerPixel each.
// - Pan moves the eye and the focal point together in the view plane, so that the point under the
//   cursor at the focal distance follows the cursor.
// - Zoom moves the eye along the line to the focal point (the camera is a perspective one, so
//   zooming is coming nearer): each wheel step in multiplies the distance by kZoomPerStep.
// A camera with no right axis (the view direction along the view-up, or the eye on the focal
// point) still gives a finite camera: any axis across the view direction stands in.
#include <glm/glm.hpp>

#include "model/Camera.h"

namespace diaphane {

class CameraController {
 public:
  static constexpr double kDegreesPerPixel = 0.4;
  static constexpr double kZoomPerStep = 0.9;
  // Zoom keeps the eye this near and this far from the focal point, far beyond any scene, so
  // that a run of wheel steps can neither put the eye on the focal point nor at infinity.
  static constexpr double kMinDistanceMm = 1e-3;
  static constexpr double kMaxDistanceMm = 1e8;

  // `pixels` is the drag in widget pixels: +x to the right, +y down.
  [[nodiscard]] static Camera orbit(const Camera& camera, glm::dvec2 pixels);
  // `viewportHeight` in pixels sets the millimetres per pixel at the focal distance.
  [[nodiscard]] static Camera pan(const Camera& camera, glm::dvec2 pixels, int viewportHeight);
  // `steps` are wheel steps (a notch is 1); positive comes nearer.
  [[nodiscard]] static Camera zoom(const Camera& camera, double steps);
};

}  // namespace diaphane
