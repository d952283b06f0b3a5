// HeadsetScene: the case is placed life size in front of the head as the desktop camera showed
// it (focal point ahead, desktop up as room up, even from a tilted head), every eye view is
// rigid, the projection is the eye's own asymmetric frustum, and the head pose comes back as a
// desktop camera that follows the head through the room.
#include <QtTest>
#include <glm/gtc/matrix_transform.hpp>

#include "ObliqueView.h"
#include "model/HeadsetScene.h"

using namespace diaphane;
using diaphane::test::obliqueCamera;
using diaphane::test::obliqueScene;

namespace {

// A standing head 1.7 m up, 0.3 m to the side, looking along -z.
HeadsetPose standingHead() {
  HeadsetPose head;
  head.positionMetres = {0.3, 1.7, 0.0};
  return head;
}

glm::dvec3 ndc(const EyeView& eye, const glm::dvec3& point) {
  const glm::dvec4 clip = eye.projection * eye.view * glm::dvec4(point, 1.0);
  return glm::dvec3(clip) / clip.w;
}

glm::dvec3 forwardOf(const Camera& camera) {
  return glm::normalize(camera.focalPoint - camera.position);
}
glm::dvec3 rightOf(const Camera& camera) {
  return glm::normalize(glm::cross(forwardOf(camera), camera.viewUp));
}
// The camera's up made perpendicular to its forward axis.
glm::dvec3 upOf(const Camera& camera) { return glm::cross(rightOf(camera), forwardOf(camera)); }

}  // namespace

class HeadsetSceneTest : public QObject {
  Q_OBJECT
 private slots:
  void theFocalPointStandsAheadOfTheHeadAsTheDesktopShowedIt() {
    const Camera desktop = obliqueCamera();
    const HeadsetPose head = standingHead();
    const HeadsetScene placed = HeadsetScene::placeInFront(desktop, head);
    const EyeView eye = placed.eye(head, HeadsetFov{}, obliqueScene());
    const glm::dvec3 centre = ndc(eye, desktop.focalPoint);
    QVERIFY(std::abs(centre.x) < 1e-9 && std::abs(centre.y) < 1e-9);
    // 0.6 m away, back along the desktop camera's line of sight: life size.
    const glm::dvec3 expected = desktop.focalPoint - forwardOf(desktop) * 600.0;
    QVERIFY(glm::distance(eye.position, expected) < 1e-9);
    // Desktop right and up are the eye's right and up.
    QVERIFY(ndc(eye, desktop.focalPoint + rightOf(desktop) * 20.0).x > 0.01);
    QVERIFY(std::abs(ndc(eye, desktop.focalPoint + rightOf(desktop) * 20.0).y) < 1e-9);
    QVERIFY(ndc(eye, desktop.focalPoint + upOf(desktop) * 20.0).y > 0.01);
  }

  void eyeViewsAreRigid() {
    const HeadsetScene placed = HeadsetScene::placeInFront(obliqueCamera(), standingHead());
    HeadsetPose eyePose = standingHead();
    eyePose.orientation = glm::angleAxis(0.4, glm::normalize(glm::dvec3(0.3, 1.0, -0.2)));
    eyePose.positionMetres += glm::dvec3(-0.032, 0.01, 0.05);
    const glm::dmat3 rotation(placed.eye(eyePose, HeadsetFov{}, obliqueScene()).view);
    const glm::dmat3 identity = glm::transpose(rotation) * rotation;
    for (int c = 0; c < 3; ++c) {
      for (int r = 0; r < 3; ++r) QVERIFY(std::abs(identity[c][r] - (c == r ? 1.0 : 0.0)) < 1e-12);
    }
    QVERIFY(std::abs(glm::determinant(rotation) - 1.0) < 1e-12);
  }

  void theProjectionIsTheEyesAsymmetricFrustum() {
    const Camera desktop = obliqueCamera();
    const HeadsetPose head = standingHead();
    const HeadsetScene placed = HeadsetScene::placeInFront(desktop, head);
    const HeadsetFov fov{-0.80, 0.65, 0.75, -0.70};
    const EyeView eye = placed.eye(head, fov, obliqueScene());
    // A point on each edge of the field of view, 600 mm ahead, lands on that edge of the image.
    const glm::dvec3 ahead = desktop.focalPoint;
    const glm::dvec3 right = rightOf(desktop);
    const glm::dvec3 up = upOf(desktop);
    QVERIFY(std::abs(ndc(eye, ahead + right * (600.0 * std::tan(fov.left))).x + 1.0) < 1e-9);
    QVERIFY(std::abs(ndc(eye, ahead + right * (600.0 * std::tan(fov.right))).x - 1.0) < 1e-9);
    QVERIFY(std::abs(ndc(eye, ahead + up * (600.0 * std::tan(fov.up))).y - 1.0) < 1e-9);
    QVERIFY(std::abs(ndc(eye, ahead + up * (600.0 * std::tan(fov.down))).y + 1.0) < 1e-9);
    // The whole case lies between the clip planes.
    const Bounds box = obliqueScene();
    for (int corner = 0; corner < 8; ++corner) {
      const glm::dvec3 p((corner & 1) ? box.max.x : box.min.x, (corner & 2) ? box.max.y : box.min.y,
                         (corner & 4) ? box.max.z : box.min.z);
      const double depth = ndc(eye, p).z;
      QVERIFY2(depth > -1.0 && depth < 1.0, qPrintable(QString::number(depth)));
    }
  }

  void aTiltedHeadStillGetsAnUprightCase() {
    const Camera desktop = obliqueCamera();
    HeadsetPose tilted = standingHead();
    tilted.orientation = glm::angleAxis(0.5, glm::dvec3(1.0, 0.0, 0.0)) *
                         glm::angleAxis(0.3, glm::dvec3(0.0, 0.0, 1.0));
    const HeadsetScene placed = HeadsetScene::placeInFront(desktop, tilted);
    // Desktop up is the room's +y, wherever the head looked.
    const glm::dvec3 roomUp = glm::dvec3(placed.roomFromPatient() * glm::dvec4(upOf(desktop), 0.0));
    QVERIFY(glm::distance(roomUp, glm::dvec3(0.0, 1.0, 0.0)) < 1e-9);
    // The focal point is at head height, 0.6 m away horizontally.
    const glm::dvec3 focal =
        glm::dvec3(placed.roomFromPatient() * glm::dvec4(desktop.focalPoint, 1.0));
    const glm::dvec3 headMm = tilted.positionMetres * 1000.0;
    QVERIFY(std::abs(focal.y - headMm.y) < 1e-9);
    QVERIFY(std::abs(glm::distance(focal, headMm) - 600.0) < 1e-9);
  }

  void theHeadComesBackAsADesktopCameraThatFollowsIt() {
    const Camera desktop = obliqueCamera();
    const HeadsetPose head = standingHead();
    const HeadsetScene placed = HeadsetScene::placeInFront(desktop, head);
    const Camera start = placed.headCamera(head, desktop.viewAngleDegrees);
    QVERIFY(glm::distance(start.focalPoint, desktop.focalPoint) < 1e-9);
    QVERIFY(glm::distance(forwardOf(start), forwardOf(desktop)) < 1e-12);
    QVERIFY(glm::distance(glm::normalize(start.viewUp), upOf(desktop)) < 1e-12);
    QCOMPARE(start.viewAngleDegrees, desktop.viewAngleDegrees);
    // A step of 100 mm to the head's right moves the camera 100 mm along the desktop's right.
    HeadsetPose stepped = head;
    stepped.positionMetres.x += 0.1;
    const Camera moved = placed.headCamera(stepped, desktop.viewAngleDegrees);
    QVERIFY(glm::distance(moved.position - start.position, rightOf(desktop) * 100.0) < 1e-9);
    // The camera's view is the eye's view of a head with that pose.
    const EyeView eye = placed.eye(stepped, HeadsetFov{}, obliqueScene());
    const glm::dmat4 difference = moved.view() - eye.view;
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) QVERIFY(std::abs(difference[c][r]) < 1e-9);
    }
  }
};

QTEST_APPLESS_MAIN(HeadsetSceneTest)
#include "HeadsetSceneTest.moc"
