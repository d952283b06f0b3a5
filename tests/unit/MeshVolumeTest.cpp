// The volume `diaphane info` reports for a mesh: the enclosed volume of a closed surface, the
// same whichever way its triangles face; none for an open surface or for coordinates that are
// not finite (once printed as -9223372036854775808 mm3, a NaN cast to an integer).
#include <QtTest>
#include <cmath>
#include <limits>

#include "geometry/MeshVolume.h"

using namespace diaphane;

namespace {

// An axis-aligned box of the given size, triangles counter-clockwise seen from outside.
Mesh box(const glm::vec3& size) {
  Mesh mesh;
  for (int corner = 0; corner < 8; ++corner) {
    mesh.positions.emplace_back((corner & 1) != 0 ? size.x : 0.0F,
                                (corner & 2) != 0 ? size.y : 0.0F,
                                (corner & 4) != 0 ? size.z : 0.0F);
  }
  mesh.indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                  2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
  mesh.computeNormals();
  return mesh;
}

Mesh inverted(Mesh mesh) {
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
    std::swap(mesh.indices[t + 1], mesh.indices[t + 2]);
  return mesh;
}

}  // namespace

class MeshVolumeTest : public QObject {
  Q_OBJECT
 private slots:
  void closedBoxGivesItsVolume() {
    const MeshVolume volume = MeshVolume::of(box({2.0F, 3.0F, 4.0F}));
    QVERIFY(volume.measured());
    QCOMPARE(volume.cubicMillimetres(), 24.0);
    QVERIFY(!volume.inwardFacing());
    QCOMPARE(std::string(volume.statusName()), std::string("measured"));
  }

  void inwardFacingBoxGivesTheSamePositiveVolume() {
    const Mesh mesh = inverted(box({2.0F, 3.0F, 4.0F}));
    QVERIFY(mesh.signedVolume() < 0.0);
    const MeshVolume volume = MeshVolume::of(mesh);
    QVERIFY(volume.measured());
    QCOMPARE(volume.cubicMillimetres(), 24.0);
    QVERIFY(volume.inwardFacing());
  }

  void openSurfaceHasNoVolume() {
    Mesh mesh = box({2.0F, 3.0F, 4.0F});
    mesh.indices.resize(mesh.indices.size() - 6);  // one face removed
    const MeshVolume volume = MeshVolume::of(mesh);
    QCOMPARE(volume.status(), MeshVolume::Status::OpenSurface);
    QCOMPARE(volume.cubicMillimetres(), 0.0);
  }

  void notFiniteCoordinatesGiveNoVolume_data() {
    QTest::addColumn<float>("coordinate");
    QTest::newRow("NaN") << std::numeric_limits<float>::quiet_NaN();
    QTest::newRow("infinity") << std::numeric_limits<float>::infinity();
    QTest::newRow("minus infinity") << -std::numeric_limits<float>::infinity();
  }
  void notFiniteCoordinatesGiveNoVolume() {
    QFETCH(float, coordinate);
    Mesh mesh = box({2.0F, 3.0F, 4.0F});
    mesh.positions[7].x = coordinate;
    const MeshVolume volume = MeshVolume::of(mesh);
    QCOMPARE(volume.status(), MeshVolume::Status::NotFinite);
    QVERIFY(!volume.measured());
    QCOMPARE(volume.cubicMillimetres(), 0.0);
    QVERIFY(!volume.inwardFacing());
  }

  // Coordinates at the top of float range: the sum stays finite in double, far beyond what an
  // integer could hold; the figure is the right one, not a cast that overflowed.
  void hugeBoxStaysFiniteAndPositive() {
    const float big = std::numeric_limits<float>::max() / 2.0F;
    const MeshVolume volume = MeshVolume::of(inverted(box({big, big, big})));
    QVERIFY(volume.measured());
    QVERIFY(std::isfinite(volume.cubicMillimetres()));
    QVERIFY(volume.cubicMillimetres() > 1e100);
    const double expected = std::pow(static_cast<double>(big), 3.0);
    QVERIFY(std::abs(volume.cubicMillimetres() - expected) <= 1e-9 * expected);
  }

  // The demo CT read as a mask once gave a closed surface "enclosing" 7e21 mm3 inside a box of
  // 1.3e19: a sum beyond the bounding box is no volume. Two shells over one box show it.
  void sumBeyondTheBoundingBoxIsNoVolume() {
    Mesh twice = box({2.0F, 3.0F, 4.0F});
    const Mesh second = box({2.0F, 3.0F, 4.0F});
    const auto offset = static_cast<std::uint32_t>(twice.positions.size());
    twice.positions.insert(twice.positions.end(), second.positions.begin(), second.positions.end());
    twice.normals.insert(twice.normals.end(), second.normals.begin(), second.normals.end());
    for (const std::uint32_t index : second.indices) twice.indices.push_back(index + offset);
    QCOMPARE(twice.signedVolume(), 48.0);
    const MeshVolume volume = MeshVolume::of(twice);
    QCOMPARE(volume.status(), MeshVolume::Status::Folded);
    QVERIFY(!volume.measured());
  }

  void emptyMeshHasNoVolume() {
    const MeshVolume volume = MeshVolume::of(Mesh{});
    QCOMPARE(volume.status(), MeshVolume::Status::Empty);
    QVERIFY(!volume.measured());
  }
};

QTEST_GUILESS_MAIN(MeshVolumeTest)
#include "MeshVolumeTest.moc"
