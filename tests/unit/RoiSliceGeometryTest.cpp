// The region of interest cut by a slice plane: a box gives its exact polygon at any rotation, an
// ellipsoid its ellipse; handles lie in the plane and dragging them moves or resizes the region.
#include <QtTest>
#include <cmath>

#include "geometry/RoiSliceGeometry.h"

using namespace diaphane;

namespace {

RegionOfInterest box() {
  RegionOfInterest roi;
  roi.enabled = true;
  roi.center = {10.0, 20.0, 30.0};
  roi.halfSize = {4.0, 6.0, 8.0};
  return roi;
}

bool contains(const std::vector<glm::dvec2>& points, const glm::dvec2& expected) {
  return std::any_of(points.begin(), points.end(),
                     [&expected](const glm::dvec2& p) { return glm::length(p - expected) < 1e-9; });
}

}  // namespace

class RoiSliceGeometryTest : public QObject {
  Q_OBJECT
 private slots:
  void boxSectionIsItsRectangle() {
    const auto outline =
        RoiSliceGeometry::outline(box(), SlicePlane(SliceOrientation::Axial, {0, 0, 33}));
    QCOMPARE(outline.size(), std::size_t{4});
    for (const glm::dvec2 corner :
         {glm::dvec2(6, 14), glm::dvec2(14, 14), glm::dvec2(14, 26), glm::dvec2(6, 26)}) {
      QVERIFY(contains(outline, corner));
    }
    QVERIFY(RoiSliceGeometry::outline(box(), SlicePlane(SliceOrientation::Axial, {0, 0, 38.5}))
                .empty());
  }

  void rotatedBoxSectionIsADiamond() {
    RegionOfInterest roi = box();
    roi.halfSize = {5.0, 5.0, 5.0};
    roi.rotationDegrees = {0.0, 0.0, 45.0};
    const auto outline =
        RoiSliceGeometry::outline(roi, SlicePlane(SliceOrientation::Axial, roi.center));
    QCOMPARE(outline.size(), std::size_t{4});
    const double r = 5.0 * std::sqrt(2.0);
    QVERIFY(contains(outline, {10.0 + r, 20.0}));
    QVERIFY(contains(outline, {10.0, 20.0 - r}));
  }

  void sphereSectionIsTheEllipse() {
    RegionOfInterest roi = box();
    roi.shape = RoiShape::Sphere;
    // Cut at half the z radius: the ellipse has the x and y radii times sqrt(3)/2.
    const auto outline =
        RoiSliceGeometry::outline(roi, SlicePlane(SliceOrientation::Axial, {0, 0, 34}), 64);
    QCOMPARE(outline.size(), std::size_t{64});
    for (const glm::dvec2& p : outline) {
      const double u = (p.x - 10.0) / (4.0 * std::sqrt(0.75));
      const double v = (p.y - 20.0) / (6.0 * std::sqrt(0.75));
      QVERIFY(std::abs(u * u + v * v - 1.0) < 1e-9);
    }
    QVERIFY(
        RoiSliceGeometry::outline(roi, SlicePlane(SliceOrientation::Axial, {0, 0, 39})).empty());
  }

  void handlesAndDrags() {
    const RegionOfInterest roi = box();
    const SlicePlane coronal(SliceOrientation::Coronal, {0, 22, 0});
    const auto handles = RoiSliceGeometry::handles(roi, coronal);
    QCOMPARE(handles.size(), std::size_t{5});  // centre, x faces, z faces
    QCOMPARE(handles[0].patient.y, 22.0);
    const RegionOfInterest moved = RoiSliceGeometry::dragged(roi, handles[0], {3.0, 0.0, -2.0});
    QVERIFY(moved.center == glm::dvec3(13.0, 20.0, 28.0));
    const auto face = std::find_if(handles.begin(), handles.end(), [](const auto& h) {
      return h.kind == RoiSliceGeometry::Handle::Kind::Face && h.axis == 2 && h.side == 1;
    });
    QVERIFY(face != handles.end());
    const RegionOfInterest taller = RoiSliceGeometry::dragged(roi, *face, {0.0, 0.0, 4.0});
    QCOMPARE(taller.halfSize.z, 10.0);
    QCOMPARE(taller.center.z, 32.0);  // the bottom face at z = 22 stayed
    const RegionOfInterest flat = RoiSliceGeometry::dragged(roi, *face, {0.0, 0.0, -100.0});
    QCOMPARE(flat.halfSize.z, RoiSliceGeometry::kMinimumSize / 2.0);
  }
};

QTEST_APPLESS_MAIN(RoiSliceGeometryTest)
#include "RoiSliceGeometryTest.moc"
