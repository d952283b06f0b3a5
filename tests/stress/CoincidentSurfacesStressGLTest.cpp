// Coincident and nearly coincident surfaces: two translucent quads of different colours at the
// same depth, or 1e-4 to 1e-2 mm apart, seen from 300 mm.
//
// Checks, for each case and each of several sub-pixel camera shifts:
// - GL vs the CPU reference at the GPU's sampling (max 2 LSB, >= 99.9 % of pixels within 1 LSB);
// - the order, precisely: in every pixel whose centre and 8 neighbours are covered by both quads
//   (per the reference's fragment counts), the front colour is the one with the larger share of
//   the pixel (red front: R > B; blue front: B > R; the two orders differ by about 80 LSB), and
//   it is the expected one in every such pixel of every shifted frame: the nearer quad when they
//   are apart, and the tie rule of docs/rendering.md when they are not (equal t: the smaller
//   RGBA8 colour key, alpha in the high byte, goes first; so red before blue at equal opacity,
//   blue first when red is more opaque). No pixel may flip under the shift;
// - the draw order does not matter (bit-identical), and a repeated frame is bit-identical.
#include <QtTest>
#include <cmath>

#include "GlRenderHarness.h"
#include "StressChecks.h"
#include "SyntheticScenes.h"

using namespace diaphane;
using diaphane::test::GlRenderHarness;

namespace {

constexpr glm::ivec2 kSize{96, 72};
constexpr double kDistance = 300.0;
constexpr double kBaseDepth = 7.3;  // away from y = 0, where interpolating y would be exact

// Blue at kBaseDepth - separation / 2 (the nearer), red at kBaseDepth + separation / 2.
Case twoQuads(double separation, float redOpacity, float blueOpacity) {
  Case scene;
  scene.name = "coincident";
  test::addSegment(
      scene, "red",
      test::quadMesh({0.0, kBaseDepth + 0.5 * separation, 0.0}, {45, 0, 0}, {0, 0, 45}),
      {1.0F, 0.1F, 0.1F}, redOpacity);
  test::addSegment(
      scene, "blue",
      test::quadMesh({0.0, kBaseDepth - 0.5 * separation, 0.0}, {45, 0, 0}, {0, 0, 45}),
      {0.1F, 0.2F, 1.0F}, blueOpacity);
  scene.visualState.renderMode = RenderMode::MeshesOnly;
  return scene;
}

// frontCamera moved across the view by (dx, dy) pixels at the focal distance.
Camera shifted(double dx, double dy) {
  Camera camera = test::frontCamera(kDistance);
  const double pixel =
      2.0 * kDistance * std::tan(glm::radians(camera.viewAngleDegrees) / 2.0) / kSize.y;
  const glm::dvec3 move(dx * pixel, 0.0, dy * pixel);  // right is +x, up is +z
  camera.position += move;
  camera.focalPoint += move;
  return camera;
}

enum class Front { Red, Blue };

// "" when every pixel inside both quads (with its 8 neighbours) shows `expected` in front.
std::string orderProblems(const test::GlFrame& frame, const reference::ReferenceImage& reference,
                          Front expected) {
  int inside = 0;
  int wrong = 0;
  std::string first;
  const auto covered = [&](int x, int y) {
    return reference.fragmentCounts[static_cast<std::size_t>(x + kSize.x * y)] == 2;
  };
  for (int y = 1; y + 1 < kSize.y; ++y) {
    for (int x = 1; x + 1 < kSize.x; ++x) {
      bool all = true;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) all = all && covered(x + dx, y + dy);
      }
      if (!all) continue;
      ++inside;
      const std::size_t offset = test::stress::topDownOffset(kSize, x, y);
      const int red = frame.rgba[offset];
      const int blue = frame.rgba[offset + 2];
      const Front front = red > blue ? Front::Red : Front::Blue;
      if (front != expected && wrong++ == 0) {
        first = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") R " +
                std::to_string(red) + " B " + std::to_string(blue);
      }
    }
  }
  if (inside < kSize.x * kSize.y / 10)
    return "only " + std::to_string(inside) + " pixels inside both quads";
  if (wrong == 0) return {};
  return std::to_string(wrong) + " of " + std::to_string(inside) +
         " pixels show the wrong surface in front; first " + first;
}

const double kShifts[][2] = {{0.0, 0.0},  {0.25, 0.0}, {0.5, 0.5}, {1.0 / 3.0, 2.0 / 3.0},
                             {0.75, 0.1}, {0.9, 0.45}};

}  // namespace

class CoincidentSurfacesStressGLTest : public QObject {
  Q_OBJECT

  std::unique_ptr<GlRenderHarness> harness_;

 private slots:
  void initTestCase() { DIAPHANE_START_GL_HARNESS(harness_); }

  void orderIsStableAndMatchesTheReference_data() {
    QTest::addColumn<double>("separation");
    QTest::addColumn<float>("redOpacity");
    QTest::addColumn<bool>("redInFront");
    // At equal depth the tie rule decides: equal alpha, so red's smaller blue byte puts it first.
    QTest::newRow("coincident, equal opacity") << 0.0 << 0.6F << true;
    // A more opaque red has the larger alpha byte, so blue goes first.
    QTest::newRow("coincident, red more opaque") << 0.0 << 0.7F << false;
    // Apart, the nearer (blue) is in front, against the tie rule: a depth collapsed to a tie
    // would show red.
    QTest::newRow("1e-4 mm") << 1e-4 << 0.6F << false;
    QTest::newRow("1e-3 mm") << 1e-3 << 0.6F << false;
    QTest::newRow("1e-2 mm") << 1e-2 << 0.6F << false;
  }

  void orderIsStableAndMatchesTheReference() {
    QFETCH(double, separation);
    QFETCH(float, redOpacity);
    QFETCH(bool, redInFront);
    const Case scene = twoQuads(separation, redOpacity, 0.6F);
    harness_->setCase(scene);
    const Front expected = redInFront ? Front::Red : Front::Blue;
    for (const auto& shift : kShifts) {
      const std::string name = "coincident-" + std::string(QTest::currentDataTag()) + "-shift-" +
                               std::to_string(shift[0]).substr(0, 4) + "-" +
                               std::to_string(shift[1]).substr(0, 4);
      const Camera camera = shifted(shift[0], shift[1]);
      const auto outcome = test::stress::checkAgainstReference(*harness_, name, scene,
                                                               scene.visualState, camera, kSize);
      QVERIFY2(outcome.problems.empty(), outcome.problems.c_str());
      // The reference itself follows the rule, and the GL image does in every inner pixel.
      const test::GlFrame referenceFrame{kSize, outcome.expected, {}};
      const std::string referenceOrder = orderProblems(referenceFrame, outcome.reference, expected);
      QVERIFY2(referenceOrder.empty(), ("reference: " + referenceOrder).c_str());
      const std::string order = orderProblems(outcome.frame, outcome.reference, expected);
      QVERIFY2(order.empty(), (name + ": " + order).c_str());
      // Whatever the draw order.
      render::RendererSettings reversed;
      reversed.drawOrder = {1, 0};
      const test::GlFrame other = harness_->render(scene.visualState, camera, kSize, reversed);
      QVERIFY2(other.rgba == outcome.frame.rgba,
               (name + ": the image depends on the draw order").c_str());
    }
  }

  void repeatedFramesWithAFixedSeedAreIdentical() {
    // Coincident quads inside a volume, so the jitter of the march matters too.
    Case scene = twoQuads(0.0, 0.5F, 0.5F);
    scene.volume = test::centredVolume({24, 24, 24}, 2.0,
                                       [](glm::ivec3 index) { return 40 * index.x + 7 * index.z; });
    scene.visualState.windowing = {500.0, 1000.0};
    scene.visualState.transferFunction.points = {{0.0, {0.9F, 0.8F, 0.7F, 0.0F}},
                                                 {1000.0, {0.9F, 0.8F, 0.7F, 0.08F}}};
    scene.visualState.renderMode = RenderMode::Hybrid;
    harness_->setCase(scene);
    render::RendererSettings seeded;
    seeded.jitterSeed = 12345;
    const auto outcome = test::stress::checkAgainstReference(
        *harness_, "coincident-hybrid-seeded", scene, scene.visualState,
        test::frontCamera(kDistance), kSize, seeded);
    QVERIFY2(outcome.problems.empty(), outcome.problems.c_str());
    for (int frame = 0; frame < 4; ++frame) {
      const test::GlFrame again =
          harness_->render(scene.visualState, test::frontCamera(kDistance), kSize, seeded);
      QVERIFY2(again.rgba == outcome.frame.rgba,
               qPrintable(QString("frame %1 differs: flicker").arg(frame + 2)));
    }
    // The seed is really used: another one moves the samples and so the image.
    render::RendererSettings other = seeded;
    other.jitterSeed = 54321;
    QVERIFY(harness_->render(scene.visualState, test::frontCamera(kDistance), kSize, other).rgba !=
            outcome.frame.rgba);
  }
};

QTEST_MAIN(CoincidentSurfacesStressGLTest)
#include "CoincidentSurfacesStressGLTest.moc"
