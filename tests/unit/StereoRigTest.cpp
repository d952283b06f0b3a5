// StereoRig: the eyes sit one interpupillary distance apart along the camera's right axis, look
// parallel, meet with zero parallax on the focal plane, show points beyond it with uncrossed and
// nearer ones with crossed parallax, never with vertical parallax, and are the mono camera at an
// interpupillary distance of 0.
#include <QtTest>
#include <glm/gtc/matrix_transform.hpp>

#include "ObliqueView.h"
#include "VolumeTestHelpers.h"
#include "model/StereoRig.h"

using namespace diaphane;
using diaphane::test::obliqueCamera;
using diaphane::test::obliqueScene;

namespace {

constexpr double kAspect = 0.8;  // one half of a 1.6:1 side-by-side view

glm::dvec2 ndc(const EyeView& eye, const glm::dvec3& point) {
  const glm::dvec4 clip = eye.projection * eye.view * glm::dvec4(point, 1.0);
  return glm::dvec2(clip) / clip.w;
}

glm::dvec3 forwardOf(const Camera& camera) {
  return glm::normalize(camera.focalPoint - camera.position);
}

}  // namespace

class StereoRigTest : public QObject {
  Q_OBJECT
 private slots:
  void eyesAreOneDistanceApartAlongTheRightAxis() {
    const Camera camera = obliqueCamera();
    const EyeView left = StereoRig::eye(camera, Eye::Left, 64.0, kAspect, obliqueScene());
    const EyeView right = StereoRig::eye(camera, Eye::Right, 64.0, kAspect, obliqueScene());
    QVERIFY(std::abs(glm::distance(left.position, right.position) - 64.0) < 1e-9);
    QVERIFY(glm::length(0.5 * (left.position + right.position) - camera.position) < 1e-9);
    const glm::dvec3 rightAxis = glm::normalize(glm::cross(forwardOf(camera), camera.viewUp));
    QVERIFY(glm::length(glm::normalize(right.position - left.position) - rightAxis) < 1e-12);
    // Parallel: both look along the mono camera's forward axis (-z of the view in world space).
    for (const EyeView* eye : {&left, &right}) {
      const glm::dvec3 lookDirection = -glm::dvec3(glm::inverse(eye->view)[2]);
      QVERIFY(glm::length(lookDirection - forwardOf(camera)) < 1e-12);
    }
  }

  void theFocalPlaneHasZeroParallaxAndNoPointHasVertical() {
    const Camera camera = obliqueCamera();
    const EyeView left = StereoRig::eye(camera, Eye::Left, 63.0, kAspect, obliqueScene());
    const EyeView right = StereoRig::eye(camera, Eye::Right, 63.0, kAspect, obliqueScene());
    const glm::dvec3 forward = forwardOf(camera);
    const glm::dvec3 rightAxis = glm::normalize(glm::cross(forward, camera.viewUp));
    const glm::dvec3 upAxis = glm::cross(rightAxis, forward);
    const double focal = glm::distance(camera.focalPoint, camera.position);
    for (const double across : {-40.0, 0.0, 25.0}) {
      for (const double up : {-30.0, 0.0, 45.0}) {
        const glm::dvec3 onPlane = camera.focalPoint + across * rightAxis + up * upAxis;
        QVERIFY(glm::length(ndc(left, onPlane) - ndc(right, onPlane)) < 1e-9);
        const glm::dvec3 beyond = onPlane + forward * 0.4 * focal;
        const glm::dvec3 nearer = onPlane - forward * 0.3 * focal;
        QVERIFY(ndc(right, beyond).x > ndc(left, beyond).x + 1e-3);  // uncrossed
        QVERIFY(ndc(right, nearer).x < ndc(left, nearer).x - 1e-3);  // crossed
        for (const glm::dvec3& point : {beyond, nearer}) {
          QVERIFY(std::abs(ndc(right, point).y - ndc(left, point).y) < 1e-9);
        }
      }
    }
  }

  // The projected horizontal disparity of a point at depth z is ipd * (1/d - 1/z) in units of
  // the focal-plane half width, the closed form of parallel cameras with shifted frusta.
  void disparityFollowsTheClosedForm() {
    const Camera camera = obliqueCamera();
    const double ipd = 70.0;
    const EyeView left = StereoRig::eye(camera, Eye::Left, ipd, kAspect, obliqueScene());
    const EyeView right = StereoRig::eye(camera, Eye::Right, ipd, kAspect, obliqueScene());
    const double focal = glm::distance(camera.focalPoint, camera.position);
    const double tangent = std::tan(glm::radians(camera.viewAngleDegrees) * 0.5);
    for (const double depth : {0.6 * focal, focal, 1.3 * focal}) {
      const glm::dvec3 point = camera.position + forwardOf(camera) * depth;
      const double disparity = ndc(right, point).x - ndc(left, point).x;
      const double expected = ipd * (1.0 / focal - 1.0 / depth) / (tangent * kAspect);
      QVERIFY2(std::abs(disparity - expected) < 1e-9,
               qPrintable(QString::number(disparity - expected)));
    }
  }

  void zeroDistanceIsTheMonoCamera() {
    const Camera camera = obliqueCamera();
    for (const Eye which : {Eye::Left, Eye::Right}) {
      const EyeView eye = StereoRig::eye(camera, which, 0.0, kAspect, obliqueScene());
      test::compareMatrix(eye.view, camera.view(), 1e-12);
      test::compareMatrix(eye.projection, camera.projection(kAspect, obliqueScene()), 1e-12);
    }
  }
};

QTEST_GUILESS_MAIN(StereoRigTest)
#include "StereoRigTest.moc"
