// RegionOfInterest::mayOverlap: false only when no point of a box can be in the region, for
// boxes and spheres, rotated or not; the margin keeps boxes that touch the region.
#include <QtTest>

#include "model/RegionOfInterest.h"

using namespace diaphane;

namespace {

Bounds box(glm::dvec3 low, glm::dvec3 high) { return {low, high, false}; }

RegionOfInterest region(RoiShape shape, glm::dvec3 rotation = glm::dvec3(0.0)) {
  RegionOfInterest roi;
  roi.enabled = true;
  roi.shape = shape;
  roi.center = {10.0, 0.0, 0.0};
  roi.halfSize = {5.0, 5.0, 5.0};
  roi.rotationDegrees = rotation;
  return roi;
}

}  // namespace

class RegionOfInterestTest : public QObject {
  Q_OBJECT
 private slots:
  void boxesApartDoNotOverlap() {
    for (const RoiShape shape : {RoiShape::Box, RoiShape::Sphere}) {
      const RegionOfInterest roi = region(shape);
      QVERIFY(!roi.mayOverlap(box({16.0, -1.0, -1.0}, {20.0, 1.0, 1.0})));
      QVERIFY(!roi.mayOverlap(box({0.0, 6.0, 0.0}, {10.0, 9.0, 1.0})));
      QVERIFY(roi.mayOverlap(box({14.0, -1.0, -1.0}, {20.0, 1.0, 1.0})));
      QVERIFY(roi.mayOverlap(box({-100.0, -100.0, -100.0}, {100.0, 100.0, 100.0})));  // around it
      QVERIFY(roi.mayOverlap(box({15.0, 0.0, 0.0}, {16.0, 1.0, 1.0})));               // touching
      QVERIFY(!roi.mayOverlap(Bounds{}));                                             // empty
    }
  }
  void rotationIsTakenIntoAccount() {
    // Turned 45 degrees about z, the cube reaches 5 * sqrt(2) = 7.07 mm along x from its centre.
    const RegionOfInterest turned = region(RoiShape::Box, {0.0, 0.0, 45.0});
    QVERIFY(turned.mayOverlap(box({16.5, -0.1, -0.1}, {17.5, 0.1, 0.1})));
    QVERIFY(!region(RoiShape::Box).mayOverlap(box({16.5, -0.1, -0.1}, {17.5, 0.1, 0.1})));
    QVERIFY(!turned.mayOverlap(box({17.2, -0.1, -0.1}, {18.0, 0.1, 0.1})));
  }
};

QTEST_APPLESS_MAIN(RegionOfInterestTest)
#include "RegionOfInterestTest.moc"
