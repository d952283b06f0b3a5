// Geometry at the extremes, GL vs the CPU reference at the GPU's sampling (max 2 LSB, >= 99.9 %
// of pixels within 1 LSB), with closed-form checks:
// - one-voxel-thin structures (a plane face-on and obliquely, a rod): visible (the centre, or
//   the rod's column, at least 40 / 20 LSB above the background in both images);
// - the camera inside the volume and inside meshes (a closed sphere around the camera): every
//   pixel's ray crosses the sphere exactly once, so no pixel shows the bare background;
// - degenerate triangles (repeated and collinear vertices, all finite) give no fragments: the
//   image is bit-identical to the one without them, and the fragment count is the same.
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "GlRenderHarness.h"
#include "StressChecks.h"
#include "SyntheticScenes.h"

Q_DECLARE_METATYPE(glm::dvec3)

using namespace diaphane;
using diaphane::test::GlRenderHarness;

namespace {

constexpr glm::ivec2 kSize{96, 72};

int red(const std::vector<std::uint8_t>& rgba, int x, int yFromBottom) {
  return rgba[test::stress::topDownOffset(kSize, x, yFromBottom)];
}

// A quad in the plane y = 0 and triangles of zero area: repeated vertices, three equal
// vertices, and exactly collinear vertices (along x, along z, and along the diagonal x = z,
// which runs through pixel centres), all inside the quad or across it.
Mesh quadWithDegenerateTriangles(bool withDegenerate) {
  Mesh mesh = test::quadMesh({0.0, 0.0, 0.0}, {30, 0, 0}, {0, 0, 30});
  if (!withDegenerate) return mesh;
  const std::vector<glm::vec3> points = {
      {-20, 0, -20}, {20, 0, 20}, {0, 0, 0},    {-25, 0, 5}, {25, 0, 5},
      {10, 0, -28},  {10, 0, 28}, {-40, -5, 0}, {0, 0, 5},
  };
  const auto base = static_cast<std::uint32_t>(mesh.positions.size());
  for (const glm::vec3& point : points) mesh.positions.push_back(point);
  for (const std::uint32_t corner : {
           0U, 0U, 1U,  // a repeated vertex
           2U, 2U, 2U,  // a point
           0U, 1U, 2U,  // collinear along the diagonal, through the image centre
           3U, 4U, 3U,  // repeated, along x
           5U, 6U, 5U,  // repeated, along z
           3U, 8U, 4U,  // collinear along x at z = 5
           7U, 7U, 2U,  // repeated, reaching out of the quad's plane
       }) {
    mesh.indices.push_back(base + corner);
  }
  mesh.computeNormals();  // the degenerate triangles add zero to the quad's normals
  return mesh;
}

}  // namespace

class GeometryStressGLTest : public QObject {
  Q_OBJECT

  std::unique_ptr<GlRenderHarness> harness_;

 private slots:
  void initTestCase() { DIAPHANE_START_GL_HARNESS(harness_); }

  void oneVoxelThinStructures_data() {
    QTest::addColumn<int>("kind");
    QTest::newRow("plane face-on") << 0;
    QTest::newRow("plane obliquely") << 1;
    QTest::newRow("rod") << 2;
  }

  void oneVoxelThinStructures() {
    QFETCH(int, kind);
    Case scene;
    scene.name = "thin";
    scene.volume = test::centredVolume({40, 40, 40}, 1.0, [kind](glm::ivec3 i) {
      if (kind == 0) return i.y == 20 ? 1000 : 0;  // one voxel thick across the view
      if (kind == 1) return i.x == 20 ? 1000 : 0;  // seen at 50 degrees
      return (i.y == 20 && i.z == 20) ? 1000 : 0;  // one voxel square, along x
    });
    VisualState& state = scene.visualState;
    state.renderMode = RenderMode::VolumeOnly;
    state.windowing = {500.0, 1200.0};
    state.transferFunction.points = {{0.0, {1.0F, 0.9F, 0.6F, 0.0F}},
                                     {1000.0, {1.0F, 0.9F, 0.6F, 0.6F}}};
    harness_->setCase(scene);
    Camera camera = test::frontCamera(kind == 2 ? 60.0 : 150.0);
    if (kind == 1)
      camera.position = {150.0 * std::sin(glm::radians(40.0)),
                         -150.0 * std::cos(glm::radians(40.0)), 10.0};
    const std::string name = "thin-" + std::string(QTest::currentDataTag());
    const auto outcome =
        test::stress::checkAgainstReference(*harness_, name, scene, state, camera, kSize);
    qInfo("%s", outcome.summary.c_str());
    QVERIFY2(outcome.problems.empty(), outcome.problems.c_str());
    // Visible: the centre for the planes; for the rod, the brightest pixel of the centre column.
    int glValue = 0;
    int expectedValue = 0;
    for (int y = 0; y < kSize.y; ++y) {
      if (kind != 2 && y != kSize.y / 2) continue;
      glValue = std::max(glValue, red(outcome.frame.rgba, kSize.x / 2, y));
      expectedValue = std::max(expectedValue, red(outcome.expected, kSize.x / 2, y));
    }
    const int least = kind == 2 ? 20 : 40;
    QVERIFY2(
        glValue >= least && expectedValue >= least,
        qPrintable(QString("not visible: GL %1, reference %2").arg(glValue).arg(expectedValue)));
  }

  void cameraInsideTheVolume_data() {
    QTest::addColumn<glm::dvec3>("position");
    QTest::newRow("inside the inner sphere") << glm::dvec3(0.0, -6.0, 2.0);
    QTest::newRow("between the spheres") << glm::dvec3(4.0, -30.0, -3.0);
  }

  void cameraInsideTheVolume() {
    QFETCH(glm::dvec3, position);
    const Case scene = test::nestedSpheres();  // hybrid: a 80 mm volume box and three spheres
    harness_->setCase(scene);
    Camera camera;
    camera.position = position;
    camera.focalPoint = position + glm::dvec3(0.1, 20.0, 0.3);
    camera.viewUp = {0.0, 0.0, 1.0};
    camera.viewAngleDegrees = 70.0;
    const auto outcome = test::stress::checkAgainstReference(
        *harness_, "inside-volume-" + std::string(QTest::currentDataTag()), scene,
        scene.visualState, camera, kSize);
    qInfo("%s", outcome.summary.c_str());
    QVERIFY2(outcome.problems.empty(), outcome.problems.c_str());
  }

  void cameraInsideAClosedSphere_data() {
    QTest::addColumn<bool>("withVolume");
    QTest::newRow("meshes") << false;
    QTest::newRow("hybrid") << true;
  }

  void cameraInsideAClosedSphere() {
    QFETCH(bool, withVolume);
    Case scene;
    scene.name = "inside a sphere";
    test::addSegment(scene, "shell", test::sphereMesh({0, 0, 0}, 45.0, 3), {0.3F, 0.8F, 1.0F},
                     0.4F);
    test::addSegment(scene, "box", test::boxMesh({0, 20, 0}, {6, 4, 6}, 20.0), {1.0F, 0.4F, 0.2F},
                     1.0F);
    scene.visualState.renderMode = RenderMode::MeshesOnly;
    if (withVolume) {
      scene.volume =
          test::centredVolume({30, 30, 30}, 2.0, [](glm::ivec3 i) { return 30 * i.z + 10 * i.x; });
      scene.visualState.windowing = {600.0, 1200.0};
      scene.visualState.transferFunction.points = {{0.0, {0.9F, 0.9F, 0.5F, 0.0F}},
                                                   {1200.0, {0.9F, 0.9F, 0.5F, 0.05F}}};
      scene.visualState.renderMode = RenderMode::Hybrid;
    }
    harness_->setCase(scene);
    Camera camera;
    camera.position = {1.0, -2.0, 0.5};
    camera.focalPoint = {0.0, 20.0, 0.0};
    camera.viewUp = {0.0, 0.0, 1.0};
    camera.viewAngleDegrees = 80.0;
    const auto outcome = test::stress::checkAgainstReference(
        *harness_, "inside-sphere-" + std::string(QTest::currentDataTag()), scene,
        scene.visualState, camera, kSize);
    qInfo("%s", outcome.summary.c_str());
    QVERIFY2(outcome.problems.empty(), outcome.problems.c_str());
    // Closed form: each ray leaves the closed sphere exactly once.
    int bare = 0;
    for (std::size_t pixel = 0; pixel < outcome.reference.fragmentCounts.size(); ++pixel) {
      bare += outcome.reference.fragmentCounts[pixel] == 0 ? 1 : 0;
    }
    QCOMPARE(bare, 0);
    for (std::size_t i = 0; i < outcome.frame.rgba.size(); i += 4) {
      const int brightest =
          std::max({outcome.frame.rgba[i], outcome.frame.rgba[i + 1], outcome.frame.rgba[i + 2]});
      QVERIFY2(brightest > 20, qPrintable(QString("pixel %1 shows the background").arg(i / 4)));
    }
    QVERIFY(outcome.frame.statistics.maxListLength >= 1);
    QVERIFY(outcome.frame.statistics.fragments >= static_cast<std::uint64_t>(kSize.x * kSize.y));
  }

  void degenerateTrianglesGiveNoFragments() {
    Case clean;
    test::addSegment(clean, "quad", quadWithDegenerateTriangles(false), {0.9F, 0.5F, 0.2F}, 0.6F);
    clean.visualState.renderMode = RenderMode::MeshesOnly;
    Case degenerate;
    test::addSegment(degenerate, "quad", quadWithDegenerateTriangles(true), {0.9F, 0.5F, 0.2F},
                     0.6F);
    // A segment of degenerate triangles only, opaque, so it also goes through the depth pre-pass.
    Mesh onlyDegenerate = quadWithDegenerateTriangles(true);
    onlyDegenerate.indices.erase(onlyDegenerate.indices.begin(),
                                 onlyDegenerate.indices.begin() + 6);
    test::addSegment(degenerate, "nothing", std::move(onlyDegenerate), {0.1F, 1.0F, 0.1F}, 1.0F);
    degenerate.visualState.renderMode = RenderMode::MeshesOnly;
    for (const auto& mesh : {degenerate.segments[0].mesh, degenerate.segments[1].mesh}) {
      for (const glm::vec3& n : mesh->normals)
        QVERIFY(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
    }
    // Looking straight down the diagonal line and slightly off it.
    for (const double x : {0.0, 0.37}) {
      Camera camera = test::frontCamera(200.0);
      camera.position.x = x;
      camera.focalPoint.x = x;
      harness_->setCase(clean);
      const test::GlFrame expected = harness_->render(clean.visualState, camera, kSize);
      harness_->setCase(degenerate);
      const auto outcome = test::stress::checkAgainstReference(
          *harness_, "degenerate-" + std::to_string(x).substr(0, 4), degenerate,
          degenerate.visualState, camera, kSize);
      QVERIFY2(outcome.problems.empty(), outcome.problems.c_str());
      QCOMPARE(outcome.frame.statistics.fragments, expected.statistics.fragments);
      QCOMPARE(outcome.frame.statistics.maxListLength, 1U);
      QCOMPARE(outcome.reference.maxFragmentCount, 1U);
      QVERIFY2(outcome.frame.rgba == expected.rgba, "degenerate triangles changed the image");
    }
  }
};

QTEST_MAIN(GeometryStressGLTest)
#include "GeometryStressGLTest.moc"
