// Mesh sections are exact: a cube, a tetrahedron and an octahedron cut by slice planes give the
// expected polygons, closed, without duplicate segments, also where vertices lie on the plane.
#include <QtTest>
#include <map>

#include "geometry/MeshPlaneSection.h"

using namespace diaphane;
using Segments = std::vector<MeshPlaneSection::Segment>;

namespace {

Mesh meshOf(std::vector<glm::vec3> positions, std::vector<std::uint32_t> indices) {
  Mesh mesh;
  mesh.positions = std::move(positions);
  mesh.indices = std::move(indices);
  mesh.computeNormals();
  return mesh;
}

// The cube [0, 10]^3, each face split into two triangles.
Mesh cube() {
  std::vector<glm::vec3> corners;
  for (int i = 0; i < 8; ++i) {
    corners.emplace_back((i & 1) * 10, ((i >> 1) & 1) * 10, ((i >> 2) & 1) * 10);
  }
  const std::uint32_t quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  std::vector<std::uint32_t> indices;
  for (const auto& q : quads) indices.insert(indices.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
  return meshOf(std::move(corners), std::move(indices));
}

Mesh tetrahedron(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& d) {
  return meshOf({a, b, c, d}, {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3});
}

Mesh octahedron() {
  return meshOf({{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}},
                {0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4, 1, 0, 5, 2, 1, 5, 3, 2, 5, 0, 3, 5});
}

bool same(const glm::dvec2& a, const glm::dvec2& b) { return glm::length(a - b) < 1e-12; }

// True when the segments are exactly the edges of the closed polygon `corners`, once each.
bool isExactlyThePolygon(const Segments& segments, const std::vector<glm::dvec2>& corners) {
  if (segments.size() != corners.size()) return false;
  std::vector<bool> used(corners.size(), false);
  for (const auto& segment : segments) {
    bool matched = false;
    for (std::size_t e = 0; e < corners.size() && !matched; ++e) {
      const glm::dvec2& p = corners[e];
      const glm::dvec2& q = corners[(e + 1) % corners.size()];
      if (used[e] || !((same(segment.a, p) && same(segment.b, q)) ||
                       (same(segment.a, q) && same(segment.b, p))))
        continue;
      used[e] = matched = true;
    }
    if (!matched) return false;
  }
  return true;
}

// Every end point is shared by exactly two segments: closed loops, no gaps, no duplicates.
bool isClosed(const Segments& segments) {
  std::map<std::pair<double, double>, int> ends;
  for (const auto& segment : segments) {
    ++ends[{segment.a.x, segment.a.y}];
    ++ends[{segment.b.x, segment.b.y}];
  }
  for (const auto& [point, count] : ends) {
    if (count != 2) return false;
  }
  return !segments.empty();
}

double totalLength(const Segments& segments) {
  double length = 0.0;
  for (const auto& segment : segments) length += glm::length(segment.b - segment.a);
  return length;
}

}  // namespace

class MeshPlaneSectionTest : public QObject {
  Q_OBJECT
 private slots:
  void cubeCutThroughItsMiddleIsItsSquare() {
    const Segments segments =
        MeshPlaneSection::compute(cube(), SlicePlane(SliceOrientation::Axial, {0, 0, 3.7}));
    QCOMPARE(segments.size(), std::size_t{8});  // two triangles per side face
    QVERIFY(isClosed(segments));
    QCOMPARE(totalLength(segments), 40.0);
    for (const auto& segment : segments) {
      for (const glm::dvec2& p : {segment.a, segment.b}) {
        const bool onEdge = p.x == 0.0 || p.x == 10.0 || p.y == 0.0 || p.y == 10.0;
        QVERIFY2(onEdge && p.x >= 0.0 && p.x <= 10.0 && p.y >= 0.0 && p.y <= 10.0,
                 qPrintable(QString("(%1, %2)").arg(p.x).arg(p.y)));
      }
    }
    // Coronal: x to the right, inferior downwards.
    const Segments coronal =
        MeshPlaneSection::compute(cube(), SlicePlane(SliceOrientation::Coronal, {0, 2.5, 0}));
    QVERIFY(isClosed(coronal));
    QCOMPARE(totalLength(coronal), 40.0);
    for (const auto& segment : coronal) QVERIFY(segment.a.y <= 0.0 && segment.a.y >= -10.0);
  }

  void planeThroughAFaceGivesItsOutlineOnce() {
    // The top face lies in the plane: its four edges, each once, and nothing from the face.
    const Segments top =
        MeshPlaneSection::compute(cube(), SlicePlane(SliceOrientation::Axial, {0, 0, 10}));
    QVERIFY(isExactlyThePolygon(top, {{0, 0}, {10, 0}, {10, 10}, {0, 10}}));
    // The bottom face: the plane counts as just below it, so it misses the cube.
    QVERIFY(
        MeshPlaneSection::compute(cube(), SlicePlane(SliceOrientation::Axial, {0, 0, 0})).empty());
  }

  void tetrahedronCutIsATriangle() {
    const Mesh mesh = tetrahedron({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1});
    const Segments segments =
        MeshPlaneSection::compute(mesh, SlicePlane(SliceOrientation::Axial, {0, 0, 0.5}));
    QVERIFY(isExactlyThePolygon(segments, {{0, 0}, {0.5, 0}, {0, 0.5}}));
  }

  void vertexOnThePlaneIsACornerWithoutDuplicates() {
    // A on the plane, B and C below, D above.
    const Mesh mesh = tetrahedron({0, 0, 0}, {2, 0, -1}, {0, 2, -1}, {0, 0, 1});
    const Segments segments =
        MeshPlaneSection::compute(mesh, SlicePlane(SliceOrientation::Axial, {0, 0, 0}));
    QVERIFY(isExactlyThePolygon(segments, {{0, 0}, {1, 0}, {0, 1}}));
    // All four equatorial vertices of an octahedron on the plane: exactly its square.
    const Segments square =
        MeshPlaneSection::compute(octahedron(), SlicePlane(SliceOrientation::Axial, {0, 0, 0}));
    QVERIFY(isExactlyThePolygon(square, {{1, 0}, {0, 1}, {-1, 0}, {0, -1}}));
  }

  void meshesThePlaneMissesGiveNothing() {
    const Mesh mesh = cube();
    const Bounds bounds = mesh.bounds();
    QVERIFY(
        MeshPlaneSection::compute(mesh, SlicePlane(SliceOrientation::Axial, {0, 0, 20}), &bounds)
            .empty());
    QVERIFY(MeshPlaneSection::compute(mesh, SlicePlane(SliceOrientation::Sagittal, {-0.5, 0, 0}),
                                      &bounds)
                .empty());
    QCOMPARE(
        MeshPlaneSection::compute(mesh, SlicePlane(SliceOrientation::Sagittal, {5, 0, 0}), &bounds)
            .size(),
        std::size_t{8});
  }
};

QTEST_APPLESS_MAIN(MeshPlaneSectionTest)
#include "MeshPlaneSectionTest.moc"
