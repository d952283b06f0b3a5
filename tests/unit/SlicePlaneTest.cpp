// The three slice planes have the radiological screen frames and letters, convert between patient
// and plane coordinates both ways, and cover a box with their extent.
#include <QtTest>

#include "geometry/SlicePlane.h"

using namespace diaphane;

Q_DECLARE_METATYPE(diaphane::SliceOrientation)

namespace {

bool near(const glm::dvec3& a, const glm::dvec3& b, double tolerance = 1e-12) {
  return glm::length(a - b) <= tolerance;
}

}  // namespace

class SlicePlaneTest : public QObject {
  Q_OBJECT
 private slots:
  void lettersFollowTheRadiologicalConvention_data() {
    QTest::addColumn<SliceOrientation>("orientation");
    QTest::addColumn<QString>("letters");  // left, right, top, bottom
    QTest::newRow("axial from the feet") << SliceOrientation::Axial << "RLAP";
    QTest::newRow("coronal from the front") << SliceOrientation::Coronal << "RLSI";
    QTest::newRow("sagittal from the left") << SliceOrientation::Sagittal << "APSI";
  }
  void lettersFollowTheRadiologicalConvention() {
    QFETCH(SliceOrientation, orientation);
    QFETCH(QString, letters);
    const SlicePlane plane(orientation, {1.0, 2.0, 3.0});
    const QString shown = QString::fromStdString(
        plane.edgeLetter(ScreenEdge::Left) + plane.edgeLetter(ScreenEdge::Right) +
        plane.edgeLetter(ScreenEdge::Top) + plane.edgeLetter(ScreenEdge::Bottom));
    QCOMPARE(shown, letters);
  }

  void framesAreOrthonormalWithTheNormalIntoTheScreen_data() {
    QTest::addColumn<SliceOrientation>("orientation");
    QTest::addColumn<int>("axis");
    QTest::newRow("axial") << SliceOrientation::Axial << 2;
    QTest::newRow("coronal") << SliceOrientation::Coronal << 1;
    QTest::newRow("sagittal") << SliceOrientation::Sagittal << 0;
  }
  void framesAreOrthonormalWithTheNormalIntoTheScreen() {
    QFETCH(SliceOrientation, orientation);
    QFETCH(int, axis);
    const SlicePlane plane(orientation, {0.0, 0.0, 0.0});
    QCOMPARE(glm::dot(plane.right(), plane.down()), 0.0);
    QCOMPARE(glm::length(plane.right()), 1.0);
    QCOMPARE(glm::length(plane.down()), 1.0);
    QVERIFY(near(glm::cross(plane.right(), plane.down()), plane.normal()));
    QCOMPARE(plane.normalAxis(), axis);
  }

  void patientAndPlaneCoordinatesRoundTrip() {
    for (const SliceOrientation orientation :
         {SliceOrientation::Axial, SliceOrientation::Coronal, SliceOrientation::Sagittal}) {
      const glm::dvec3 through(12.5, -40.25, 97.0);
      const SlicePlane plane(orientation, through);
      QCOMPARE(plane.signedDistance(through), 0.0);
      QVERIFY(near(plane.toPatient(plane.toPlane(through)), through));
      const glm::dvec2 uv(-3.5, 71.0);
      const glm::dvec2 back = plane.toPlane(plane.toPatient(uv));
      QCOMPARE(back.x, uv.x);
      QCOMPARE(back.y, uv.y);
      // A point off the plane projects orthogonally onto it.
      const glm::dvec3 off = through + plane.normal() * 8.0 + plane.right() * 2.0;
      QCOMPARE(plane.signedDistance(off), 8.0);
      QVERIFY(near(plane.toPatient(plane.toPlane(off)), through + plane.right() * 2.0));
    }
  }

  void movingKeepsTheInPlaneCoordinates() {
    SlicePlane plane(SliceOrientation::Coronal, {0.0, 5.0, 0.0});
    const glm::dvec3 point(4.0, 5.0, -6.0);
    const glm::dvec2 before = plane.toPlane(point);
    plane.passThrough({100.0, 9.0, 100.0});
    QCOMPARE(plane.position(), 9.0);
    const glm::dvec2 after = plane.toPlane(point);
    QCOMPARE(after.x, before.x);
    QCOMPARE(after.y, before.y);
    QCOMPARE(before.x, 4.0);
    QCOMPARE(before.y, 6.0);  // down is inferior
  }

  void extentCoversTheBox() {
    Bounds box;
    box.extend({-10.0, 20.0, 30.0});
    box.extend({40.0, 70.0, 90.0});
    const SlicePlane sagittal(SliceOrientation::Sagittal, {0.0, 0.0, 0.0});
    const PlaneRect rect = sagittal.extent(box);
    QCOMPARE(rect.min.x, 20.0);
    QCOMPARE(rect.max.x, 70.0);
    QCOMPARE(rect.min.y, -90.0);
    QCOMPARE(rect.max.y, -30.0);
    QVERIFY(SlicePlane(SliceOrientation::Axial, {}).extent(Bounds{}).empty());
  }
};

QTEST_APPLESS_MAIN(SlicePlaneTest)
#include "SlicePlaneTest.moc"
