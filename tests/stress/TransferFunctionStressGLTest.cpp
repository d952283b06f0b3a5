// Classification at the extremes: the whole int16 range in the volume, windows 1 HU wide
// (also at both ends of int16), a transfer function of opacity 0 everywhere, of opacity 1
// everywhere, and a spike 1 HU wide. Checks:
// - GL vs the CPU reference at the GPU's sampling: max 2 LSB, >= 99.9 % of pixels within 1 LSB;
// - opacity 0: every pixel is the background exactly (0 LSB);
// - opacity 1: every ray that enters the volume shows the colour of its first sample, which for
//   a constant colour is that colour exactly (0 LSB); rays that miss show the background.
#include <QtTest>
#include <cmath>

#include "GlRenderHarness.h"
#include "StressChecks.h"
#include "SyntheticScenes.h"
#include "reference/Compositing.h"
#include "reference/PixelRay.h"
#include "reference/RayClipper.h"

using namespace diaphane;
using diaphane::test::GlRenderHarness;

namespace {

constexpr glm::ivec2 kSize{80, 60};

Case volumeCase(const std::shared_ptr<Volume>& volume) {
  Case scene;
  scene.name = "classification";
  scene.volume = volume;
  scene.visualState.renderMode = RenderMode::VolumeOnly;
  return scene;
}

// -32768 in one corner to 32767 in the other, with a band of voxels alternating between the two
// extremes (trilinear interpolation across the whole range).
std::shared_ptr<Volume> fullRangeVolume() {
  const glm::ivec3 dims(32);
  return test::centredVolume(dims, 1.5, [dims](glm::ivec3 i) {
    if (i.z >= 12 && i.z < 16) return ((i.x + i.y) % 2 == 0) ? -32768 : 32767;
    const double f = static_cast<double>(i.x + i.y + i.z) / (3.0 * (dims.x - 1));
    return static_cast<int>(std::lround(-32768.0 + 65535.0 * f));
  });
}

// Values `low` and `low` + 1 only, in blobs, so the trilinear HU takes every value in between.
std::shared_ptr<Volume> twoValueVolume(int low) {
  return test::centredVolume(
      {30, 20, 30}, 2.0, [low](glm::ivec3 i) { return low + ((i.x / 3 + i.y / 4 + i.z / 2) % 2); });
}

Camera obliqueCamera() {
  Camera camera = test::frontCamera(125.0);
  camera.position = glm::dvec3(45.0, -115.0, 30.0);
  return camera;
}

}  // namespace

class TransferFunctionStressGLTest : public QObject {
  Q_OBJECT

  std::unique_ptr<GlRenderHarness> harness_;

 private slots:
  void initTestCase() { DIAPHANE_START_GL_HARNESS(harness_); }

  void wholeInt16Range() {
    Case scene = volumeCase(fullRangeVolume());
    QCOMPARE(scene.volume->valueRange().first, std::int16_t{-32768});
    QCOMPARE(scene.volume->valueRange().second, std::int16_t{32767});
    VisualState& state = scene.visualState;
    state.windowing = {-0.5, 65535.0};  // [-32768, 32767]
    state.transferFunction.points = {{-32768.0, {0.0F, 0.2F, 1.0F, 0.0F}},
                                     {0.0, {0.1F, 1.0F, 0.3F, 0.04F}},
                                     {32767.0, {1.0F, 0.2F, 0.1F, 0.12F}}};
    harness_->setCase(scene);
    const auto outcome = test::stress::checkAgainstReference(*harness_, "int16-range", scene, state,
                                                             obliqueCamera(), kSize);
    qInfo("%s", outcome.summary.c_str());
    QVERIFY2(outcome.problems.empty(), outcome.problems.c_str());
  }

  void windowOneHuWide_data() {
    QTest::addColumn<int>("low");
    QTest::newRow("at 100 HU") << 100;
    QTest::newRow("at the bottom of int16") << -32768;
    QTest::newRow("at the top of int16") << 32766;
  }

  void windowOneHuWide() {
    QFETCH(int, low);
    Case scene = volumeCase(twoValueVolume(low));
    VisualState& state = scene.visualState;
    state.windowing = {low + 0.5, 1.0};  // [low, low + 1]: the greyscale ramp over 1 HU
    state.transferFunction.enabled = false;
    state.transferFunction.greyscaleOpacity = 0.15F;
    harness_->setCase(scene);
    const auto outcome = test::stress::checkAgainstReference(
        *harness_, "window-1hu-" + std::to_string(low), scene, state, obliqueCamera(), kSize);
    qInfo("%s", outcome.summary.c_str());
    QVERIFY2(outcome.otherProblems.empty(), outcome.otherProblems.c_str());
    // At the bottom of int16 this needs -32768 HU read back exactly: a 16-bit normalized
    // volume texture (SNORM) reads it as -32767, which turns those voxels opaque white here.
    QVERIFY2(outcome.imageProblems.empty(), outcome.imageProblems.c_str());
  }

  void opacityZeroShowsTheBackgroundExactly() {
    Case scene = volumeCase(fullRangeVolume());
    VisualState& state = scene.visualState;
    state.windowing = {-0.5, 65535.0};
    state.transferFunction.points = {{-32768.0, {1.0F, 1.0F, 1.0F, 0.0F}},
                                     {32767.0, {1.0F, 0.5F, 0.0F, 0.0F}}};
    state.background = {0.2F, 0.4F, 0.6F};
    harness_->setCase(scene);
    const auto outcome = test::stress::checkAgainstReference(*harness_, "opacity-0", scene, state,
                                                             obliqueCamera(), kSize);
    QVERIFY2(outcome.problems.empty(), outcome.problems.c_str());
    std::vector<std::uint8_t> background(outcome.frame.rgba.size(), 255);
    for (std::size_t i = 0; i < background.size(); i += 4) {
      for (std::size_t channel = 0; channel < 3; ++channel) {
        background[i + channel] =
            reference::Compositing::toByte(state.background[static_cast<int>(channel)]);
      }
    }
    const std::string closed = test::stress::closedFormProblems(
        "opacity-0-closed-form", outcome.frame, background, {}, 0, 1.0);
    QVERIFY2(closed.empty(), closed.c_str());
  }

  void opacityOneShowsTheFirstSample() {
    Case scene = volumeCase(fullRangeVolume());
    VisualState& state = scene.visualState;
    state.windowing = {-0.5, 65535.0};
    // Bytes 204, 115 and 51, none a rounding tie.
    const glm::vec3 colour(0.8F, 0.45F, 0.2F);
    state.transferFunction.points = {{-32768.0, glm::vec4(colour, 1.0F)},
                                     {32767.0, glm::vec4(colour, 1.0F)}};
    harness_->setCase(scene);
    const Camera camera = obliqueCamera();
    const auto outcome =
        test::stress::checkAgainstReference(*harness_, "opacity-1", scene, state, camera, kSize);
    QVERIFY2(outcome.problems.empty(), outcome.problems.c_str());
    const glm::dmat4 inverse =
        glm::inverse(GlRenderHarness::projectionFor(camera, kSize, scene) * camera.view());
    std::vector<std::uint8_t> expected(outcome.frame.rgba.size(), 255);
    std::vector<bool> grazing(static_cast<std::size_t>(kSize.x * kSize.y), false);
    int hits = 0;
    for (int y = 0; y < kSize.y; ++y) {
      for (int x = 0; x < kSize.x; ++x) {
        const auto ray = reference::PixelRay::through({x + 0.5, y + 0.5}, kSize, inverse);
        const auto box = reference::RayClipper::volumeBox(ray, scene.volume->patientToIndex(),
                                                          scene.volume->dimensions());
        const double length = box.empty() ? 0.0 : box.exit - box.enter;
        const std::size_t offset = test::stress::topDownOffset(kSize, x, y);
        for (std::size_t channel = 0; channel < 3; ++channel) {
          expected[offset + channel] =
              length > 0.0 ? reference::Compositing::toByte(colour[static_cast<int>(channel)]) : 0;
        }
        hits += length > 0.0 ? 1 : 0;
        // A ray that only grazes the box may enter it in double and miss it in float.
        grazing[offset / 4] = length > 0.0 && length < 1e-3;
      }
    }
    QVERIFY(hits > kSize.x * kSize.y / 5);
    const std::string closed = test::stress::closedFormProblems(
        "opacity-1-closed-form", outcome.frame, expected, grazing, 0, 1.0);
    QVERIFY2(closed.empty(), closed.c_str());
    // A colour that changes with HU: the first sample's colour, as the reference finds it.
    state.transferFunction.points = {{-32768.0, {0.0F, 0.3F, 1.0F, 1.0F}},
                                     {32767.0, {1.0F, 0.6F, 0.0F, 1.0F}}};
    const auto varying = test::stress::checkAgainstReference(*harness_, "opacity-1-varying", scene,
                                                             state, camera, kSize);
    QVERIFY2(varying.problems.empty(), varying.problems.c_str());
  }

  void spikeOneHuWide() {
    // A smooth radial ramp, 0 HU at the rim to 200 HU at the centre: the spike at 100 HU is a
    // thin shell, hit by about one sample in three along a ray.
    Case scene = volumeCase(test::centredVolume({40, 40, 40}, 2.0, [](glm::ivec3 i) {
      const double r = glm::length(glm::dvec3(i) - 19.5) / 19.5;
      return static_cast<int>(std::lround(200.0 * std::max(0.0, 1.0 - r)));
    }));
    VisualState& state = scene.visualState;
    state.windowing = {0.0, 2000.0};
    state.transferFunction.points = {{99.5, {1.0F, 0.8F, 0.2F, 0.0F}},
                                     {100.0, {1.0F, 0.8F, 0.2F, 0.9F}},
                                     {100.5, {1.0F, 0.8F, 0.2F, 0.0F}}};
    harness_->setCase(scene);
    const auto outcome = test::stress::checkAgainstReference(*harness_, "spike-1hu", scene, state,
                                                             obliqueCamera(), kSize);
    qInfo("%s", outcome.summary.c_str());
    QVERIFY2(outcome.problems.empty(), outcome.problems.c_str());
    // The shell shows: a good share of the pixels is clearly not background.
    int shown = 0;
    for (std::size_t i = 0; i < outcome.expected.size(); i += 4)
      shown += outcome.expected[i] > 20 ? 1 : 0;
    QVERIFY2(shown > kSize.x * kSize.y / 10,
             qPrintable(QString("%1 pixels show the spike").arg(shown)));
  }
};

QTEST_MAIN(TransferFunctionStressGLTest)
#include "TransferFunctionStressGLTest.moc"
