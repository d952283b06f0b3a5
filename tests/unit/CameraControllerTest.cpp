// CameraController: orbit keeps the distance to the focal point and turns by its angle per pixel,
// and orbiting back returns; pan slides the eye and the focal point together in the view plane so
// that the focal point follows the cursor; zoom changes only the distance, within its bounds; and
// zero, huge and degenerate inputs (the view direction along the view-up, the eye on the focal
// point) still give finite cameras.
#include <QtTest>
#include <array>
#include <cmath>
#include <limits>

#include "ObliqueView.h"
#include "model/CameraController.h"

using namespace diaphane;
using diaphane::test::obliqueCamera;
using diaphane::test::obliqueScene;

namespace {

constexpr double kHugePixels = 2147483647.0;  // the most a QPoint can carry

glm::dvec3 offsetOf(const Camera& camera) { return camera.position - camera.focalPoint; }
double distanceOf(const Camera& camera) { return glm::length(offsetOf(camera)); }
glm::dvec3 forwardOf(const Camera& camera) {
  return glm::normalize(camera.focalPoint - camera.position);
}
glm::dvec3 rightOf(const Camera& camera) {
  return glm::normalize(glm::cross(forwardOf(camera), camera.viewUp));
}

double degreesBetween(const glm::dvec3& a, const glm::dvec3& b) {
  return glm::degrees(std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
}

// A camera square to its view-up (as every standard view is), looking obliquely at the scene.
Camera squareObliqueCamera() {
  Camera camera = obliqueCamera();
  const glm::dvec3 right = rightOf(camera);
  camera.viewUp = glm::normalize(glm::cross(right, forwardOf(camera)));
  return camera;
}

// Looking along the z axis, which is also its view-up: lookAt has no right axis to build.
Camera lookingAlongTheViewUp() {
  Camera camera;
  camera.position = {0.0, 0.0, -500.0};
  camera.focalPoint = {0.0, 0.0, 0.0};
  camera.viewUp = {0.0, 0.0, 1.0};
  return camera;
}

Camera eyeOnTheFocalPoint() {
  Camera camera = obliqueCamera();
  camera.position = camera.focalPoint;
  return camera;
}

bool finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool finite(const glm::dmat4& m) {
  for (int column = 0; column < 4; ++column) {
    for (int row = 0; row < 4; ++row) {
      if (!std::isfinite(m[column][row])) return false;
    }
  }
  return true;
}

bool finite(const Camera& camera) {
  return finite(camera.position) && finite(camera.focalPoint) && finite(camera.viewUp) &&
         std::isfinite(camera.viewAngleDegrees);
}

void compareVector(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance) {
  QVERIFY2(glm::length(actual - expected) <= tolerance,
           qPrintable(QStringLiteral("(%1, %2, %3) vs (%4, %5, %6)")
                          .arg(actual.x)
                          .arg(actual.y)
                          .arg(actual.z)
                          .arg(expected.x)
                          .arg(expected.y)
                          .arg(expected.z)));
}

// Where `point` appears in a viewport of `size` pixels (top-left origin, y down).
glm::dvec2 pixelOf(const Camera& camera, const glm::dvec3& point, glm::dvec2 size) {
  const glm::dmat4 viewProjection =
      camera.projection(size.x / size.y, obliqueScene()) * camera.view();
  const glm::dvec4 clip = viewProjection * glm::dvec4(point, 1.0);
  const glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
  return {(ndc.x + 1.0) * 0.5 * size.x, (1.0 - ndc.y) * 0.5 * size.y};
}

}  // namespace

class CameraControllerTest : public QObject {
  Q_OBJECT
 private slots:
  void orbitKeepsTheDistanceToTheFocalPoint() {
    const Camera start = obliqueCamera();
    for (const glm::dvec2 pixels :
         {glm::dvec2(40.0, 0.0), glm::dvec2(0.0, -75.0), glm::dvec2(-13.0, 220.0)}) {
      const Camera turned = CameraController::orbit(start, pixels);
      QVERIFY(turned.focalPoint == start.focalPoint);
      QCOMPARE(turned.viewAngleDegrees, start.viewAngleDegrees);
      QVERIFY(std::abs(distanceOf(turned) - distanceOf(start)) < 1e-9 * distanceOf(start));
      QVERIFY(std::abs(glm::length(turned.viewUp) - 1.0) < 1e-12);
      QVERIFY(degreesBetween(offsetOf(turned), offsetOf(start)) > 1.0);  // it did turn
    }
  }

  // Dragging right carries the eye to the camera's left about the view-up; dragging down carries
  // it up about the right axis (the scene turns with the cursor).
  void orbitTurnsByItsAnglePerPixel() {
    const Camera start = squareObliqueCamera();
    const double pixels = 25.0;
    const double expected = 10.0;  // 0.4 degrees a pixel
    const Camera across = CameraController::orbit(start, {pixels, 0.0});
    QVERIFY(std::abs(degreesBetween(offsetOf(across), offsetOf(start)) - expected) < 1e-9);
    QVERIFY(glm::dot(offsetOf(across) - offsetOf(start), rightOf(start)) < 0.0);
    compareVector(across.viewUp, start.viewUp, 1e-12);
    const Camera down = CameraController::orbit(start, {0.0, pixels});
    QVERIFY(std::abs(degreesBetween(offsetOf(down), offsetOf(start)) - expected) < 1e-9);
    QVERIFY(glm::dot(offsetOf(down) - offsetOf(start), start.viewUp) > 0.0);
    compareVector(rightOf(down), rightOf(start), 1e-12);
    QVERIFY(std::abs(degreesBetween(down.viewUp, start.viewUp) - expected) < 1e-9);
    QVERIFY(std::abs(glm::dot(down.viewUp, forwardOf(down))) < 1e-12);  // still square
  }

  // With a tilted view-up the horizontal turn is still about the view-up: the eye keeps its
  // height along it and turns by the angle per pixel around it.
  void orbitTurnsAboutATiltedViewUp() {
    const Camera start = obliqueCamera();
    const Camera turned = CameraController::orbit(start, {-60.0, 0.0});
    const glm::dvec3 up = start.viewUp;
    QVERIFY(std::abs(glm::dot(offsetOf(turned), up) - glm::dot(offsetOf(start), up)) < 1e-9);
    const auto acrossUp = [&up](const glm::dvec3& v) { return v - glm::dot(v, up) * up; };
    const double turnedBy = degreesBetween(acrossUp(offsetOf(turned)), acrossUp(offsetOf(start)));
    QVERIFY(std::abs(turnedBy - 24.0) < 1e-9);
  }

  void orbitingBackReturnsToTheStart() {
    const Camera start = obliqueCamera();
    Camera camera = start;
    const std::array<glm::dvec2, 4> drags{{{17.0, 0.0}, {0.0, -23.0}, {0.0, 23.0}, {-17.0, 0.0}}};
    for (const glm::dvec2 drag : drags) camera = CameraController::orbit(camera, drag);
    compareVector(camera.position, start.position, 1e-9);
    compareVector(camera.viewUp, start.viewUp, 1e-12);
    QVERIFY(camera.focalPoint == start.focalPoint);
    // A whole turn of horizontal pixels is the start again too.
    camera = CameraController::orbit(start, {360.0 / CameraController::kDegreesPerPixel, 0.0});
    compareVector(camera.position, start.position, 1e-9);
  }

  // The point under the cursor at the focal distance follows the cursor: the old focal point is
  // seen `pixels` away from the centre after the pan, also when the view-up is not square to
  // the view direction (lookAt squares it; the pan must slide along the screen's up).
  void panMovesTheFocalPointAndTheEyeInTheViewPlane_data() {
    QTest::addColumn<bool>("tilted");
    QTest::newRow("view-up square to the view") << false;
    QTest::newRow("view-up tilted") << true;
  }
  void panMovesTheFocalPointAndTheEyeInTheViewPlane() {
    QFETCH(bool, tilted);
    const Camera start = tilted ? obliqueCamera() : squareObliqueCamera();
    if (tilted) QVERIFY(std::abs(glm::dot(glm::normalize(start.viewUp), forwardOf(start))) > 0.05);
    const glm::dvec2 size(800.0, 600.0);
    const glm::dvec2 pixels(37.0, -21.0);
    const Camera moved = CameraController::pan(start, pixels, static_cast<int>(size.y));
    const glm::dvec3 shift = moved.focalPoint - start.focalPoint;
    compareVector(moved.position - start.position, shift, 1e-9);
    QVERIFY(moved.viewUp == start.viewUp);
    QVERIFY(std::abs(glm::dot(shift, forwardOf(start))) < 1e-9);
    const double millimetresPerPixel =
        2.0 * distanceOf(start) * std::tan(glm::radians(start.viewAngleDegrees) / 2.0) / size.y;
    QVERIFY(std::abs(glm::length(shift) - glm::length(pixels) * millimetresPerPixel) < 1e-9);
    const glm::dvec2 seen = pixelOf(moved, start.focalPoint, size);
    QVERIFY2(glm::length(seen - (size / 2.0 + pixels)) < 1e-6,
             qPrintable(QStringLiteral("at (%1, %2)").arg(seen.x).arg(seen.y)));
  }

  void panScalesWithTheDistance() {
    const Camera start = squareObliqueCamera();
    const Camera farther = CameraController::zoom(start, -3.0);
    const double near =
        glm::length(CameraController::pan(start, {10.0, 0.0}, 500).focalPoint - start.focalPoint);
    const double far = glm::length(CameraController::pan(farther, {10.0, 0.0}, 500).focalPoint -
                                   farther.focalPoint);
    QVERIFY(std::abs(far / near - distanceOf(farther) / distanceOf(start)) < 1e-9);
  }

  // The camera is a perspective one: zoom moves the eye along its line to the focal point, and
  // the view angle, the focal point, the direction and the view-up stay.
  void zoomChangesOnlyTheDistance() {
    const Camera start = obliqueCamera();
    for (const double steps : {1.0, -2.0, 0.5}) {
      const Camera zoomed = CameraController::zoom(start, steps);
      QVERIFY(std::abs(distanceOf(zoomed) - distanceOf(start) * std::pow(0.9, steps)) <
              1e-9);  // 0.9 a step
      QVERIFY(zoomed.focalPoint == start.focalPoint);
      QVERIFY(zoomed.viewUp == start.viewUp);
      QCOMPARE(zoomed.viewAngleDegrees, start.viewAngleDegrees);
      compareVector(forwardOf(zoomed), forwardOf(start), 1e-12);
    }
    QVERIFY(distanceOf(CameraController::zoom(start, 1.0)) <
            distanceOf(start));  // a step in comes nearer
    const Camera back = CameraController::zoom(CameraController::zoom(start, 4.0), -4.0);
    compareVector(back.position, start.position, 1e-9);
  }

  void zoomStaysWithinItsDistances() {
    const Camera start = obliqueCamera();
    const double infinity = std::numeric_limits<double>::infinity();
    for (const double steps : {1e6, infinity}) {
      const Camera nearest = CameraController::zoom(start, steps);
      QVERIFY(std::abs(distanceOf(nearest) - CameraController::kMinDistanceMm) < 1e-9);
      compareVector(forwardOf(nearest), forwardOf(start), 1e-9);
    }
    for (const double steps : {-1e6, -infinity}) {
      const Camera farthest = CameraController::zoom(start, steps);
      QVERIFY(std::abs(distanceOf(farthest) / CameraController::kMaxDistanceMm - 1.0) < 1e-12);
      compareVector(forwardOf(farthest), forwardOf(start), 1e-9);
    }
  }

  void zeroDeltasLeaveTheCamera() {
    const Camera start = obliqueCamera();
    for (const Camera& same :
         {CameraController::orbit(start, {0.0, 0.0}), CameraController::pan(start, {0.0, 0.0}, 600),
          CameraController::zoom(start, 0.0)}) {
      compareVector(same.position, start.position, 1e-12);
      compareVector(same.focalPoint, start.focalPoint, 1e-12);
      compareVector(same.viewUp, start.viewUp, 1e-12);
    }
  }

  void hugeDeltasGiveFiniteCameras() {
    const std::array<Camera, 3> starts{obliqueCamera(),
                                       CameraController::zoom(obliqueCamera(), -1e6),
                                       CameraController::zoom(obliqueCamera(), 1e6)};
    for (const Camera& start : starts) {
      for (const double pixels : {kHugePixels, -kHugePixels}) {
        const Camera turned = CameraController::orbit(start, {pixels, -pixels});
        QVERIFY(finite(turned));
        QVERIFY(finite(turned.view()));
        QVERIFY(std::abs(distanceOf(turned) - distanceOf(start)) < 1e-6 * distanceOf(start));
        for (const int height : {0, 1, 1080}) {
          const Camera moved = CameraController::pan(start, {pixels, pixels}, height);
          QVERIFY(finite(moved));
          QVERIFY(finite(moved.view()));
        }
      }
    }
  }

  // lookAt has no right axis for these; the moves stand one in and stay finite, and an orbit
  // leaves a camera whose view-up is square to its view direction again.
  void degenerateCamerasGiveFiniteCameras() {
    for (const Camera& start : {lookingAlongTheViewUp(), eyeOnTheFocalPoint()}) {
      for (const glm::dvec2 pixels :
           {glm::dvec2(0.0, 0.0), glm::dvec2(30.0, -40.0), glm::dvec2(kHugePixels, kHugePixels)}) {
        QVERIFY(finite(CameraController::orbit(start, pixels)));
        QVERIFY(finite(CameraController::pan(start, pixels, 600)));
        QVERIFY(finite(CameraController::zoom(start, pixels.x)));
      }
    }
    const Camera along = lookingAlongTheViewUp();
    const Camera turned = CameraController::orbit(along, {30.0, -40.0});
    QVERIFY(std::abs(distanceOf(turned) - distanceOf(along)) < 1e-9);
    QVERIFY(std::abs(glm::dot(turned.viewUp, forwardOf(turned))) < 1e-12);
    QVERIFY(finite(turned.view()));
    const Camera moved = CameraController::pan(along, {30.0, -40.0}, 600);
    const glm::dvec3 shift = moved.focalPoint - along.focalPoint;
    QVERIFY(glm::length(shift) > 1.0);
    QVERIFY(std::abs(glm::dot(shift, forwardOf(along))) < 1e-9);  // across the view, not along it
  }
};

QTEST_GUILESS_MAIN(CameraControllerTest)
#include "CameraControllerTest.moc"
