// MeshLevels: a closed sphere gives coarser levels, each about a quarter of the one before,
// still closed and consistently oriented, with error estimates that grow and that the real
// distance from the sphere stays within; an open surface gives none; the choice of level
// follows the pixel's size.
#include <QtTest>
#include <cmath>

#include "SyntheticScenes.h"
#include "geometry/MeshLevels.h"
#include "geometry/MeshTopology.h"

using namespace diaphane;

namespace {

constexpr double kRadius = 40.0;

// The farthest any vertex or triangle centroid of `mesh` lies from the sphere's surface.
double largestDistanceFromSphere(const Mesh& mesh) {
  double largest = 0.0;
  for (const glm::vec3& p : mesh.positions) {
    largest = std::max(largest, std::abs(glm::length(glm::dvec3(p)) - kRadius));
  }
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const glm::dvec3 centroid = (glm::dvec3(mesh.positions[mesh.indices[t]]) +
                                 glm::dvec3(mesh.positions[mesh.indices[t + 1]]) +
                                 glm::dvec3(mesh.positions[mesh.indices[t + 2]])) /
                                3.0;
    largest = std::max(largest, std::abs(glm::length(centroid) - kRadius));
  }
  return largest;
}

}  // namespace

class MeshLevelsTest : public QObject {
  Q_OBJECT
 private slots:
  void aClosedMeshGetsCoarserClosedLevels() {
    const Mesh sphere = test::sphereMesh(glm::dvec3(0.0), kRadius, 6);  // 81 920 triangles
    const double fullDistance = largestDistanceFromSphere(sphere);
    const std::vector<MeshLevel> levels = MeshLevels::build(sphere);
    QVERIFY(levels.size() >= 3);
    std::size_t before = sphere.triangleCount();
    double lastError = 0.0;
    for (const MeshLevel& level : levels) {
      const std::size_t triangles = level.mesh->triangleCount();
      QVERIFY2(triangles < before / 3 && triangles > before / 5,
               qPrintable(QString("%1 after %2").arg(triangles).arg(before)));
      const TopologyReport topology = MeshTopology::analyse(*level.mesh);
      QVERIFY(topology.watertight());
      QVERIFY(topology.consistentlyOriented());
      QVERIFY(level.errorMm > lastError);
      // The estimate covers the surface's real move (the full mesh's own chord error aside).
      const double moved = largestDistanceFromSphere(*level.mesh) - fullDistance;
      QVERIFY2(moved <= level.errorMm,
               qPrintable(QString("moved %1 mm, estimated %2 mm").arg(moved).arg(level.errorMm)));
      QCOMPARE(level.mesh->normals.size(), level.mesh->positions.size());
      before = triangles;
      lastError = level.errorMm;
    }
    QVERIFY(before >= MeshLevels::kFewestTriangles);
  }

  void anOpenOrSmallMeshGetsNone() {
    Mesh open = test::sphereMesh(glm::dvec3(0.0), kRadius, 5);
    open.indices.resize(open.indices.size() - 3);  // one triangle less: a hole
    QVERIFY(MeshLevels::build(open).empty());
    QVERIFY(MeshLevels::build(test::sphereMesh(glm::dvec3(0.0), kRadius, 2)).empty());
  }

  void theLevelFollowsThePixelSize() {
    const std::vector<double> levels{0.1, 0.4, 1.6};  // the coarser levels' errors, mm
    QCOMPARE(MeshLevels::choose(levels, 1.0, 0.0), std::size_t{0});  // off: the full mesh
    QCOMPARE(MeshLevels::choose(levels, 0.1, 0.5), std::size_t{0});  // 0.05 mm allowed
    QCOMPARE(MeshLevels::choose(levels, 0.2, 0.5), std::size_t{1});  // 0.1 mm
    QCOMPARE(MeshLevels::choose(levels, 1.0, 0.5), std::size_t{2});  // 0.5 mm
    QCOMPARE(MeshLevels::choose(levels, 4.0, 0.5), std::size_t{3});  // 2 mm
    QCOMPARE(MeshLevels::choose({}, 4.0, 0.5), std::size_t{0});
    QCOMPARE(MeshLevels::choose(levels, 0.0, 0.5), std::size_t{0});
  }

  void everySegmentOfACaseGetsItsLevels() {
    Case shown;
    for (int i = 0; i < 3; ++i) {
      Segment segment;
      segment.name = "sphere " + std::to_string(i);
      segment.mesh = std::make_shared<const Mesh>(
          test::sphereMesh(glm::dvec3(100.0 * i, 0.0, 0.0), kRadius, 5));
      shown.segments.push_back(segment);
    }
    MeshLevels::buildFor(shown, 2);
    for (const Segment& segment : shown.segments) QVERIFY(!segment.levels.empty());
  }
};

QTEST_GUILESS_MAIN(MeshLevelsTest)
#include "MeshLevelsTest.moc"
