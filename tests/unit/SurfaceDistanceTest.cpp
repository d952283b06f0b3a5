// SurfaceDistance: the distance to one triangle in each of its regions (face, edge, vertex), the
// grid's answer equal to a search of every triangle, and the distance between two surfaces: 0
// for the same mesh, the radial gap for two concentric spheres.
#include <QtTest>
#include <cmath>
#include <limits>
#include <random>

#include "SyntheticScenes.h"
#include "geometry/SurfaceDistance.h"

using namespace diaphane;

namespace {

Mesh oneTriangle() {
  Mesh mesh;
  mesh.positions = {{0.0F, 0.0F, 0.0F}, {4.0F, 0.0F, 0.0F}, {0.0F, 4.0F, 0.0F}};
  mesh.normals.assign(3, glm::vec3(0.0F, 0.0F, 1.0F));
  mesh.indices = {0, 1, 2};
  return mesh;
}

// Every triangle tried: the oracle for the grid's search.
double bruteForce(const Mesh& mesh, const glm::dvec3& point) {
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    Mesh single;
    for (std::size_t corner = 0; corner < 3; ++corner) {
      single.positions.push_back(mesh.positions[mesh.indices[3 * t + corner]]);
      single.indices.push_back(static_cast<std::uint32_t>(corner));
    }
    // One triangle's grid is a single cell: its answer is the triangle's exact distance.
    nearest = std::min(nearest, SurfaceDistance(single).to(point));
  }
  return nearest;
}

}  // namespace

class SurfaceDistanceTest : public QObject {
  Q_OBJECT
 private slots:
  void eachRegionOfATriangle_data() {
    QTest::addColumn<double>("x");
    QTest::addColumn<double>("y");
    QTest::addColumn<double>("z");
    QTest::addColumn<double>("distance");
    QTest::newRow("above the face") << 1.0 << 1.0 << 3.0 << 3.0;
    QTest::newRow("on the face") << 1.0 << 2.0 << 0.0 << 0.0;
    QTest::newRow("beside the edge on y = 0") << 2.0 << -3.0 << 4.0 << 5.0;
    QTest::newRow("beside the hypotenuse") << 3.0 << 3.0 << 0.0 << std::sqrt(2.0);
    QTest::newRow("past the corner at the origin") << -3.0 << -4.0 << 0.0 << 5.0;
    QTest::newRow("past the corner on x") << 7.0 << 0.0 << 4.0 << 5.0;
    QTest::newRow("far away") << 400.0 << 0.0 << 300.0 << std::hypot(396.0, 300.0);
  }
  void eachRegionOfATriangle() {
    QFETCH(double, x);
    QFETCH(double, y);
    QFETCH(double, z);
    QFETCH(double, distance);
    QVERIFY(std::abs(SurfaceDistance(oneTriangle()).to({x, y, z}) - distance) < 1e-9);
  }

  void theGridFindsTheNearestTriangle() {
    const Mesh sphere = test::sphereMesh(glm::dvec3(5.0, -3.0, 2.0), 20.0, 3);
    const SurfaceDistance distance(sphere);
    std::mt19937 generator(7);
    std::uniform_real_distribution<double> coordinate(-45.0, 45.0);
    for (int i = 0; i < 300; ++i) {
      const glm::dvec3 point(coordinate(generator), coordinate(generator), coordinate(generator));
      const double expected = bruteForce(sphere, point);
      QVERIFY2(std::abs(distance.to(point) - expected) < 1e-9,
               qPrintable(QString("%1 against %2").arg(distance.to(point)).arg(expected)));
    }
  }

  // With `enough`, a point nearer than it gets some distance no greater; a farther one its
  // exact distance, so that a largest distance comes out the same.
  void enoughStopsOnlyTheSearchesThatCannotRaiseAMaximum() {
    const Mesh sphere = test::sphereMesh(glm::dvec3(0.0), 20.0, 3);
    const SurfaceDistance distance(sphere);
    const glm::dvec3 near(0.0, 0.0, 23.0);
    const glm::dvec3 far(0.0, 30.0, 30.0);
    QVERIFY(distance.to(near, 5.0) <= 5.0);
    QCOMPARE(distance.to(far, 5.0), distance.to(far));
    QVERIFY(distance.to(far) > 5.0);
  }

  void aSurfaceWithoutTrianglesIsInfinitelyFar() {
    QVERIFY(std::isinf(SurfaceDistance(Mesh{}).to({0.0, 0.0, 0.0})));
    Mesh notFinite = oneTriangle();
    notFinite.positions[1].x = std::numeric_limits<float>::quiet_NaN();
    QVERIFY(std::isinf(SurfaceDistance(notFinite).to({0.0, 0.0, 0.0})));
    QVERIFY(std::isinf(
        SurfaceDistance(oneTriangle()).to({std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0})));
  }

  // Two triangles of a millimetre at the far corners of a flat square kilometre: cells of their
  // own size would number 10^12; the grid grows its cells instead, and stays exact.
  void aWideFlatSurfaceKeepsItsGridSmall() {
    Mesh corners;
    corners.positions = {{-5e5F, -5e5F, 0.0F},        {-5e5F + 1.0F, -5e5F, 0.0F},
                         {-5e5F, -5e5F + 1.0F, 0.0F}, {5e5F, 5e5F, 0.0F},
                         {5e5F - 1.0F, 5e5F, 0.0F},   {5e5F, 5e5F - 1.0F, 0.0F}};
    corners.normals.assign(6, glm::vec3(0.0F, 0.0F, 1.0F));
    corners.indices = {0, 1, 2, 3, 5, 4};
    const SurfaceDistance distance(corners);
    QVERIFY(std::abs(distance.to({-5e5 - 3.0, -5e5 - 4.0, 0.0}) - 5.0) < 1e-6);
    QVERIFY(std::abs(distance.to({5e5, 5e5, 12.0}) - 12.0) < 1e-6);
  }

  // Fifty triangles across a 200 mm box among a fine sphere of 5 mm: cells fitted to neither
  // size, each large triangle listed in many of them, and the distances still exact.
  void largeTrianglesAmongSmallOnesAreFoundExactly() {
    Mesh mixed = test::sphereMesh(glm::dvec3(0.0), 5.0, 5);
    std::mt19937 generator(11);
    std::uniform_real_distribution<double> coordinate(-100.0, 100.0);
    for (int i = 0; i < 50; ++i) {
      for (int corner = 0; corner < 3; ++corner) {
        mixed.indices.push_back(static_cast<std::uint32_t>(mixed.positions.size()));
        mixed.positions.emplace_back(coordinate(generator), coordinate(generator),
                                     coordinate(generator));
        mixed.normals.emplace_back(0.0F, 0.0F, 1.0F);
      }
    }
    const SurfaceDistance distance(mixed);
    for (int i = 0; i < 20; ++i) {
      const glm::dvec3 point(coordinate(generator), coordinate(generator), coordinate(generator));
      QVERIFY(std::abs(distance.to(point) - bruteForce(mixed, point)) < 1e-9);
    }
  }

  void theSameMeshIsNoDistanceAway() {
    const Mesh sphere = test::sphereMesh(glm::dvec3(0.0), 30.0, 4);
    QCOMPARE(SurfaceDistance::between(sphere, sphere), 0.0);
  }

  // The larger sphere's vertices stand 2 mm outside the smaller's (the same directions); the
  // smaller's flat triangles lie inside its own radius, so the gap is 2 mm plus at most their
  // chord depth.
  void concentricSpheresAreTheirGapApart() {
    const Mesh inner = test::sphereMesh(glm::dvec3(0.0), 40.0, 4);
    const Mesh outer = test::sphereMesh(glm::dvec3(0.0), 42.0, 2);
    const double gap = SurfaceDistance::between(inner, outer);
    // Chord depth of the coarser mesh's triangles: its centroids' distance inside its radius.
    double chord = 0.0;
    for (std::size_t t = 0; t < outer.triangleCount(); ++t) {
      glm::dvec3 centroid(0.0);
      for (std::size_t corner = 0; corner < 3; ++corner)
        centroid += glm::dvec3(outer.positions[outer.indices[3 * t + corner]]) / 3.0;
      chord = std::max(chord, 42.0 - glm::length(centroid));
    }
    QVERIFY2(gap >= 2.0 - 1e-4 && gap <= 2.0 + chord + 0.5,
             qPrintable(QString("gap %1 mm, chord %2 mm").arg(gap).arg(chord)));
  }
};

QTEST_GUILESS_MAIN(SurfaceDistanceTest)
#include "SurfaceDistanceTest.moc"
