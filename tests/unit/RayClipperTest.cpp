// The ray clipper (core/reference/RayClipper, twin of snippets/ray.glsl and roi.glsl) against
// closed forms: the volume box, the ROI box and ball, and a rotated ROI.
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "NumberText.h"
#include "reference/PixelRay.h"
#include "reference/RayClipper.h"

using namespace diaphane;
using namespace diaphane::reference;

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
const double kSqrt2 = std::sqrt(2.0);

PixelRay makeRay(const glm::dvec3& origin, const glm::dvec3& direction, double farT = 1000.0) {
  return PixelRay::along(origin, direction, farT);
}

bool near(const RayInterval& interval, double enter, double exit, double tolerance = 1e-9) {
  return std::abs(interval.enter - enter) <= tolerance &&
         std::abs(interval.exit - exit) <= tolerance;
}

std::string describe(const RayInterval& interval) {
  return test::numberText("[%.15g, %.15g]", interval.enter, interval.exit);
}

}  // namespace

class RayClipperTest : public QObject {
  Q_OBJECT
 private slots:
  // The volume box is whole voxels, index -0.5 .. n - 0.5, here with spacing (2, 2, 3) and an
  // offset, so the patient box is x in [9, 29], y in [-6, 34], z in [-0.5, 89.5]; and a sheared
  // (gantry-tilt) volume. The t of each interval is worked out by hand.
  void volumeBoxIntersection() {
    glm::dmat4 indexToPatient(1.0);
    indexToPatient[0] = {2.0, 0.0, 0.0, 0.0};
    indexToPatient[1] = {0.0, 2.0, 0.0, 0.0};
    indexToPatient[2] = {0.0, 0.0, 3.0, 0.0};
    indexToPatient[3] = {10.0, -5.0, 1.0, 1.0};
    const glm::dmat4 toIndex = glm::inverse(indexToPatient);
    const glm::ivec3 dims{10, 20, 30};
    RayInterval i = RayClipper::volumeBox(makeRay({0, 0, 10}, {1, 0, 0}), toIndex, dims);
    QVERIFY2(near(i, 9.0, 29.0), describe(i).c_str());
    i = RayClipper::volumeBox(makeRay({40, 0, 10}, {-1, 0, 0}), toIndex, dims);
    QVERIFY2(near(i, 11.0, 31.0), describe(i).c_str());
    // Diagonal in x-y from (0, -20): x in [9, 29] for t in [9, 29] sqrt 2, y in [-6, 34] for
    // t in [14, 54] sqrt 2.
    i = RayClipper::volumeBox(makeRay({0, -20, 10}, {1, 1, 0}), toIndex, dims);
    QVERIFY2(near(i, 14.0 * kSqrt2, 29.0 * kSqrt2), describe(i).c_str());
    // Parallel to a face, outside it: empty. Pointing away: the interval is behind the origin.
    QVERIFY(RayClipper::volumeBox(makeRay({0, 40, 10}, {1, 0, 0}), toIndex, dims).empty());
    QVERIFY(RayClipper::volumeBox(makeRay({0, 0, 10}, {0, 0, 1}), toIndex, dims).empty());
    i = RayClipper::volumeBox(makeRay({0, 0, 10}, {-1, 0, 0}), toIndex, dims);
    QVERIFY2(near(i, -29.0, -9.0), describe(i).c_str());
    // Sheared: patient = (i, j + k, k), 10^3 voxels. Along +z from (5, 5, -20): k = z needs
    // z in [-0.5, 9.5], j = 5 - z needs z in [-4.5, 5.5]; so t = z + 20 in [19.5, 25.5].
    glm::dmat4 sheared(1.0);
    sheared[2] = {0.0, 1.0, 1.0, 0.0};
    i = RayClipper::volumeBox(makeRay({5, 5, -20}, {0, 0, 1}), glm::inverse(sheared), {10, 10, 10});
    QVERIFY2(near(i, 19.5, 25.5), describe(i).c_str());
  }

  void ballAndBoxRoi() {
    RegionOfInterest roi;
    // Off: the whole ray.
    RayInterval i = RayClipper::roi(makeRay({0, 0, 0}, {1, 0, 0}), roi);
    QVERIFY(i.enter == -kInfinity && i.exit == kInfinity);
    QVERIFY(RayClipper::insideRoi({1e6, 0, 0}, roi));
    // A ball of radius 10 at (5, 0, 0).
    roi = RegionOfInterest{
        true, RoiShape::Sphere, {5.0, 0.0, 0.0}, glm::dvec3(10.0), glm::dvec3(0.0), false};
    i = RayClipper::roi(makeRay({-20, 0, 0}, {1, 0, 0}), roi);
    QVERIFY2(near(i, 15.0, 35.0), describe(i).c_str());
    i = RayClipper::roi(makeRay({-20, 6, 0}, {1, 0, 0}), roi);  // half-chord sqrt(100 - 36) = 8
    QVERIFY2(near(i, 17.0, 33.0), describe(i).c_str());
    QVERIFY(RayClipper::roi(makeRay({-20, 10.5, 0}, {1, 0, 0}), roi).empty());
    QVERIFY(RayClipper::insideRoi({14.9, 0, 0}, roi));
    QVERIFY(!RayClipper::insideRoi({12.0, 8.0, 0}, roi));  // 7^2 + 8^2 > 10^2
    // An ellipsoid: half-axes (10, 5, 5).
    roi.halfSize = {10.0, 5.0, 5.0};
    i = RayClipper::roi(makeRay({5, -20, 0}, {0, 1, 0}), roi);
    QVERIFY2(near(i, 15.0, 25.0), describe(i).c_str());
    i = RayClipper::roi(makeRay({-20, 0, 0}, {1, 0, 0}), roi);
    QVERIFY2(near(i, 15.0, 35.0), describe(i).c_str());
    // y = 3 on the ellipsoid (x-5)^2/100 + y^2/25 = 1: x - 5 = +-8.
    i = RayClipper::roi(makeRay({-20, 3, 0}, {1, 0, 0}), roi);
    QVERIFY2(near(i, 17.0, 33.0), describe(i).c_str());
    // A box, half-size (10, 20, 30) at the origin.
    roi = RegionOfInterest{
        true, RoiShape::Box, glm::dvec3(0.0), {10.0, 20.0, 30.0}, glm::dvec3(0.0), false};
    i = RayClipper::roi(makeRay({-50, 0, 0}, {1, 0, 0}), roi);
    QVERIFY2(near(i, 40.0, 60.0), describe(i).c_str());
    i = RayClipper::roi(makeRay({0, -50, 0}, {0, 1, 0}), roi);
    QVERIFY2(near(i, 30.0, 70.0), describe(i).c_str());
    i = RayClipper::roi(makeRay({0, 0, -50}, {0, 0, 1}), roi);
    QVERIFY2(near(i, 20.0, 80.0), describe(i).c_str());
    QVERIFY(RayClipper::roi(makeRay({-50, 21, 0}, {1, 0, 0}), roi).empty());
    QVERIFY(RayClipper::insideRoi({9.9, -19.9, 29.9}, roi));
    QVERIFY(!RayClipper::insideRoi({10.1, 0, 0}, roi));
    // Intervals intersect by the larger entry and the smaller exit.
    const RayInterval both = RayClipper::intersect({1.0, 5.0}, {3.0, 9.0});
    QVERIFY(both.enter == 3.0 && both.exit == 5.0);
    QVERIFY(RayClipper::intersect({1.0, 2.0}, {3.0, 9.0}).empty());
  }

  // The ROI's rotation: about x, then y, then z, all about the patient axes.
  void rotatedRoi() {
    // A bar 20 x 4 x 4 turned 90 degrees about z lies along y.
    RegionOfInterest roi{true, RoiShape::Box, glm::dvec3(0.0), {10.0, 2.0, 2.0}, {0.0, 0.0, 90.0},
                         false};
    RayInterval i = RayClipper::roi(makeRay({0, -50, 0}, {0, 1, 0}), roi);
    QVERIFY2(near(i, 40.0, 60.0), describe(i).c_str());
    i = RayClipper::roi(makeRay({-50, 0, 0}, {1, 0, 0}), roi);
    QVERIFY2(near(i, 48.0, 52.0), describe(i).c_str());
    // A cube turned 45 degrees about z is a diamond in x-y: a ray along x through the centre
    // enters and leaves at the vertical edges, 10 sqrt 2 from it.
    roi = RegionOfInterest{true, RoiShape::Box, glm::dvec3(0.0), glm::dvec3(10.0), {0.0, 0.0, 45.0},
                           false};
    i = RayClipper::roi(makeRay({-50, 0, 0}, {1, 0, 0}), roi);
    QVERIFY2(near(i, 50.0 - 10.0 * kSqrt2, 50.0 + 10.0 * kSqrt2), describe(i).c_str());
    QVERIFY(RayClipper::insideRoi({13.0, 0.0, 0.0}, roi));
    QVERIFY(!RayClipper::insideRoi({9.0, 9.0, 0.0}, roi));
    roi.rotationDegrees = glm::dvec3(0.0);
    QVERIFY(!RayClipper::insideRoi({13.0, 0.0, 0.0}, roi));
    QVERIFY(RayClipper::insideRoi({9.0, 9.0, 0.0}, roi));
    // The order: 90 about y takes the bar's x axis to -z, then 90 about z leaves it on z. (Were
    // z applied first, the bar would lie along y.)
    roi = RegionOfInterest{
        true, RoiShape::Box, glm::dvec3(0.0), {10.0, 1.0, 1.0}, {0.0, 90.0, 90.0}, false};
    i = RayClipper::roi(makeRay({0, 0, -50}, {0, 0, 1}), roi);
    QVERIFY2(near(i, 40.0, 60.0), describe(i).c_str());
    i = RayClipper::roi(makeRay({0, -50, 0}, {0, 1, 0}), roi);
    QVERIFY2(near(i, 49.0, 51.0), describe(i).c_str());
    // And about its own centre: an ellipsoid (10, 5, 5) at (0, 7, 0) turned 90 about z.
    roi = RegionOfInterest{
        true, RoiShape::Sphere, {0.0, 7.0, 0.0}, {10.0, 5.0, 5.0}, {0.0, 0.0, 90.0}, false};
    i = RayClipper::roi(makeRay({0, -50, 0}, {0, 1, 0}), roi);
    QVERIFY2(near(i, 47.0, 67.0), describe(i).c_str());
    i = RayClipper::roi(makeRay({-50, 7, 0}, {1, 0, 0}), roi);
    QVERIFY2(near(i, 45.0, 55.0), describe(i).c_str());
  }
};

QTEST_GUILESS_MAIN(RayClipperTest)
#include "RayClipperTest.moc"
