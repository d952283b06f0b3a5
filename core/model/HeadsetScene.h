#pragma once
// Where the case stands in a headset's tracking space, and the view and projection of each eye
// in patient millimetres, so that the hybrid renderer draws a headset eye exactly as it draws
// any other view.
// - The case is life size (1 mm of the patient is 1 mm in the room) and is placed when the
//   session starts: its focal point `distance` in front of the head, seen from the side the
//   desktop camera saw it from, with the desktop camera's up as the room's up.
// - Each eye's view is rigid (no scale), so depths, steps and lighting stay in millimetres; the
//   projection is the eye's asymmetric frustum with the clip planes fitted to the case as
//   Camera::projection does.
// - headCamera() turns a head pose back into a desktop camera, so that the desktop view follows
//   the headset.
#include <glm/glm.hpp>

#include "model/Camera.h"
#include "model/HeadsetPose.h"
#include "model/Mesh.h"
#include "model/StereoRig.h"

namespace diaphane {

class HeadsetScene {
 public:
  static constexpr double kDefaultDistanceMetres = 0.6;

  // Places the case for a head at `head`, as `desktop` shows it.
  static HeadsetScene placeInFront(const Camera& desktop, const HeadsetPose& head,
                                   double distanceMetres = kDefaultDistanceMetres);

  // The eye at `pose` with field of view `fov`, for the case's `scene` bounds.
  [[nodiscard]] EyeView eye(const HeadsetPose& pose, const HeadsetFov& fov,
                            const Bounds& scene) const;
  // The desktop camera at `head`: its position, forward and up in patient space, focused as far
  // ahead as the case was placed, with `viewAngleDegrees` as the desktop's field of view.
  [[nodiscard]] Camera headCamera(const HeadsetPose& head, double viewAngleDegrees) const;
  // Where a pose of the room is in patient millimetres, and its forward (-z) direction there.
  [[nodiscard]] glm::dvec3 patientPosition(const HeadsetPose& pose) const;
  [[nodiscard]] glm::dvec3 patientForward(const HeadsetPose& pose) const;
  // Patient millimetres to the tracking space in millimetres (a rigid transform).
  [[nodiscard]] const glm::dmat4& roomFromPatient() const { return roomFromPatient_; }

 private:
  explicit HeadsetScene(const glm::dmat4& roomFromPatient, double focusMillimetres);
  [[nodiscard]] glm::dmat4 roomFromPose(const HeadsetPose& pose) const;

  glm::dmat4 roomFromPatient_{1.0};
  glm::dmat4 patientFromRoom_{1.0};
  double focusMillimetres_ = 600.0;
};

}  // namespace diaphane
