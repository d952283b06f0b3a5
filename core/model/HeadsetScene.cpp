#include "model/HeadsetScene.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace diaphane {
namespace {

constexpr double kMillimetresPerMetre = 1000.0;
const glm::dvec3 kRoomUp{0.0, 1.0, 0.0};
const glm::dvec3 kPoseForward{0.0, 0.0, -1.0};
const glm::dvec3 kPoseUp{0.0, 1.0, 0.0};

// The columns right, up and backward (+z) of a frame looking along `forward`: the rotation from
// a pose's own axes to those directions.
glm::dmat3 frameLooking(const glm::dvec3& forward, const glm::dvec3& up) {
  const glm::dvec3 right = glm::normalize(glm::cross(forward, up));
  const glm::dvec3 trueUp = glm::cross(right, forward);
  return glm::dmat3(right, trueUp, -forward);
}

// The head's forward direction in the horizontal plane: a case placed at the start of a session
// stands upright even when the head was tilted.
glm::dvec3 levelForward(const HeadsetPose& head) {
  glm::dvec3 forward = head.orientation * kPoseForward;
  forward.y = 0.0;
  const double length = glm::length(forward);
  return length > 1e-6 ? forward / length : kPoseForward;
}

}  // namespace

HeadsetScene::HeadsetScene(const glm::dmat4& roomFromPatient, double focusMillimetres)
    : roomFromPatient_(roomFromPatient),
      patientFromRoom_(glm::inverse(roomFromPatient)),
      focusMillimetres_(focusMillimetres) {}

HeadsetScene HeadsetScene::placeInFront(const Camera& desktop, const HeadsetPose& head,
                                        double distanceMetres) {
  const glm::dvec3 cameraForward = glm::normalize(desktop.focalPoint - desktop.position);
  const glm::dmat3 patientFrame = frameLooking(cameraForward, desktop.viewUp);
  const glm::dvec3 forward = levelForward(head);
  const glm::dmat3 roomFrame = frameLooking(forward, kRoomUp);
  // Rotation taking the desktop camera's right, up and forward onto the room's.
  const glm::dmat3 rotation = roomFrame * glm::transpose(patientFrame);
  const double distance = distanceMetres * kMillimetresPerMetre;
  const glm::dvec3 target = head.positionMetres * kMillimetresPerMetre + forward * distance;
  glm::dmat4 roomFromPatient = glm::translate(glm::dmat4(1.0), target) * glm::dmat4(rotation) *
                               glm::translate(glm::dmat4(1.0), -desktop.focalPoint);
  return HeadsetScene(roomFromPatient, distance);
}

glm::dmat4 HeadsetScene::roomFromPose(const HeadsetPose& pose) const {
  return glm::translate(glm::dmat4(1.0), pose.positionMetres * kMillimetresPerMetre) *
         glm::mat4_cast(glm::normalize(pose.orientation));
}

EyeView HeadsetScene::eye(const HeadsetPose& pose, const HeadsetFov& fov,
                          const Bounds& scene) const {
  EyeView result;
  const glm::dmat4 patientFromEye = patientFromRoom_ * roomFromPose(pose);
  result.view = glm::inverse(patientFromEye);
  result.position = glm::dvec3(patientFromEye[3]);
  // The clip planes of a camera at the eye looking where the eye looks, as the desktop fits them.
  Camera atEye;
  atEye.position = result.position;
  atEye.focalPoint = result.position +
                     glm::dvec3(patientFromEye * glm::dvec4(kPoseForward, 0.0)) * focusMillimetres_;
  atEye.viewUp = glm::dvec3(patientFromEye * glm::dvec4(kPoseUp, 0.0));
  const glm::dvec2 planes = atEye.clipPlanes(scene);
  result.projection =
      glm::frustum(planes.x * std::tan(fov.left), planes.x * std::tan(fov.right),
                   planes.x * std::tan(fov.down), planes.x * std::tan(fov.up), planes.x, planes.y);
  return result;
}

glm::dvec3 HeadsetScene::patientPosition(const HeadsetPose& pose) const {
  return glm::dvec3(patientFromRoom_ * glm::dvec4(pose.positionMetres * kMillimetresPerMetre, 1.0));
}

glm::dvec3 HeadsetScene::patientForward(const HeadsetPose& pose) const {
  const glm::dvec3 roomForward = glm::normalize(pose.orientation) * kPoseForward;
  return glm::normalize(glm::dvec3(patientFromRoom_ * glm::dvec4(roomForward, 0.0)));
}

Camera HeadsetScene::headCamera(const HeadsetPose& head, double viewAngleDegrees) const {
  const glm::dmat4 patientFromHead = patientFromRoom_ * roomFromPose(head);
  Camera camera;
  camera.position = glm::dvec3(patientFromHead[3]);
  const glm::dvec3 forward = glm::dvec3(patientFromHead * glm::dvec4(kPoseForward, 0.0));
  camera.focalPoint = camera.position + forward * focusMillimetres_;
  camera.viewUp = glm::dvec3(patientFromHead * glm::dvec4(kPoseUp, 0.0));
  camera.viewAngleDegrees = viewAngleDegrees;
  return camera;
}

}  // namespace diaphane
