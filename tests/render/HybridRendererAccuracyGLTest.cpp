// The GL renderer against the CPU reference and against closed forms.
//
// Tolerances (8-bit units, LSB):
// - same sampling as the reference (same step, jitter seed, RGBA8 nodes): max |error| <= 2 and
//   >= 99.9 % of pixels with every channel within 1 LSB. What is left is float32 vs double
//   arithmetic, GPU trilinear weights and the odd pixel centre on a triangle edge.
// - pre-integration (RendererSettings::preintegrated) against the reference's twin at the same
//   sampling: the same bounds, 2 LSB and 99.9 % within 1 LSB.
// - closed forms: the slab's T = (1 - a0)^(L / unit) and the planes' over-composite, within 1 LSB
//   plus rounding (2 LSB), since the GL image is 8-bit.
#include <QtTest>
#include <cmath>

#include "GlRenderHarness.h"
#include "SyntheticScenes.h"
#include "reference/Compositing.h"
#include "reference/PixelRay.h"
#include "reference/RayClipper.h"
#include "reference/SurfaceShading.h"

using namespace diaphane;
using diaphane::test::GlRenderHarness;

namespace {

constexpr glm::ivec2 kSize{96, 72};

std::uint8_t channelAt(const test::GlFrame& frame, int x, int yFromBottom, int channel) {
  const int row = frame.size.y - 1 - yFromBottom;
  return frame.rgba[static_cast<std::size_t>(4 * (x + frame.size.x * row) + channel)];
}

}  // namespace

class HybridRendererAccuracyGLTest : public QObject {
  Q_OBJECT

  std::unique_ptr<GlRenderHarness> harness_;

  // GL vs the reference at the GPU's sampling, with the images kept on failure.
  void expectSameAsReference(const std::string& name, const Case& scene, const VisualState& state,
                             const render::RendererSettings& settings = {},
                             const Camera& camera = test::frontCamera()) {
    harness_->setCase(scene);
    const auto check = harness_->compareWithReference(name, state, camera, kSize, settings);
    qInfo("%s", check.summary.c_str());
    QCOMPARE(check.glErrors, 0U);
    QVERIFY2(check.passed, check.summary.c_str());
  }

 private slots:
  void initTestCase() {
    harness_ = std::make_unique<GlRenderHarness>();
    if (!harness_->isValid()) QSKIP(("no usable GL 4.5: " + harness_->error()).c_str());
  }

  void slabMatchesClosedForm() {
    const float alpha = 0.03F;
    const Case scene = test::homogeneousSlab(alpha);
    harness_->setCase(scene);
    const Camera camera = test::frontCamera();
    for (const double step : {0.7, 2.0, 3.3}) {
      render::RendererSettings settings;
      settings.stepMm = step;
      const test::GlFrame frame = harness_->render(scene.visualState, camera, kSize, settings);
      const glm::dmat4 inverse =
          glm::inverse(GlRenderHarness::projectionFor(camera, kSize, scene) * camera.view());
      int worst = 0;
      for (int y = 0; y < kSize.y; ++y) {
        for (int x = 0; x < kSize.x; ++x) {
          const auto ray = reference::PixelRay::through({x + 0.5, y + 0.5}, kSize, inverse);
          const auto box = reference::RayClipper::volumeBox(ray, scene.volume->patientToIndex(),
                                                            scene.volume->dimensions());
          const double length = box.empty() ? 0.0 : box.exit - box.enter;
          const double expected = 1.0 - std::pow(1.0 - static_cast<double>(alpha), length);
          worst = std::max(worst, std::abs(int{channelAt(frame, x, y, 0)} -
                                           int{reference::Compositing::toByte(expected)}));
        }
      }
      QVERIFY2(worst <= 1,
               qPrintable(QString("step %1 mm: %2 LSB off the closed form").arg(step).arg(worst)));
    }
  }

  void planesMatchClosedForm() {
    const Case scene = test::colouredPlanes(0.5F);
    harness_->setCase(scene);
    const Camera camera = test::frontCamera();
    const test::GlFrame frame = harness_->render(scene.visualState, camera, kSize);
    const glm::dmat4 inverse =
        glm::inverse(GlRenderHarness::projectionFor(camera, kSize, scene) * camera.view());
    const auto ray =
        reference::PixelRay::through({kSize.x / 2 + 0.5, kSize.y / 2 + 0.5}, kSize, inverse);
    glm::dvec4 accumulated(0.0);
    for (int plane = 0; plane < 3; ++plane) {
      const glm::dvec3 colour(scene.visualState.segments[static_cast<std::size_t>(plane)].color);
      const glm::dvec4 shaded = reference::Compositing::quantize8(
          reference::SurfaceShading::shadeSurface(colour, 0.5, {0.0, -1.0, 0.0}, -ray.direction));
      reference::Compositing::over(accumulated, shaded);
    }
    for (int channel = 0; channel < 3; ++channel) {
      const int expected = reference::Compositing::toByte(accumulated[channel]);
      const int actual = channelAt(frame, kSize.x / 2, kSize.y / 2, channel);
      QVERIFY2(std::abs(actual - expected) <= 1,
               qPrintable(QString("channel %1: %2 vs %3").arg(channel).arg(actual).arg(expected)));
    }
    QCOMPARE(frame.statistics.maxListLength, 3U);
    QCOMPARE(channelAt(frame, 0, 0, 0), std::uint8_t{0});  // outside the planes: background
  }

  void analyticScenesMatchReference() {
    expectSameAsReference("slab", test::homogeneousSlab(0.03F),
                          test::homogeneousSlab(0.03F).visualState);
    const Case planes = test::colouredPlanes(0.5F);
    expectSameAsReference("planes", planes, planes.visualState);
    const Case spheres = test::nestedSpheres();
    expectSameAsReference("nested-spheres", spheres, spheres.visualState);
    const Case bars = test::crossingBars();
    expectSameAsReference("crossing-bars", bars, bars.visualState);
    const Case boundary = test::meshThroughVolumeBoundary();
    expectSameAsReference("mesh-through-boundary", boundary, boundary.visualState);
  }

  void preintegratedScenesMatchReference() {
    render::RendererSettings settings;
    settings.preintegrated = true;
    const Case slab = test::homogeneousSlab(0.03F);
    expectSameAsReference("preintegrated-slab", slab, slab.visualState, settings);
    const Case ramp = test::linearRamp(0.6F, 6.0);
    expectSameAsReference("preintegrated-ramp", ramp, ramp.visualState, settings);
    const Case spheres = test::nestedSpheres();
    expectSameAsReference("preintegrated-nested-spheres", spheres, spheres.visualState, settings);
    VisualState shaded = spheres.visualState;
    shaded.gradientShading = true;
    expectSameAsReference("preintegrated-shaded-spheres", spheres, shaded, settings);
    const Case bars = test::crossingBars();
    expectSameAsReference("preintegrated-crossing-bars", bars, bars.visualState, settings);
    const Case boundary = test::meshThroughVolumeBoundary();
    expectSameAsReference("preintegrated-mesh-through-boundary", boundary, boundary.visualState,
                          settings);
    settings.stepMm = 2.3;  // pieces about a voxel long, many cut by the sphere meshes
    expectSameAsReference("preintegrated-spheres-long-steps", spheres, spheres.visualState,
                          settings);
  }
};

QTEST_MAIN(HybridRendererAccuracyGLTest)
#include "HybridRendererAccuracyGLTest.moc"
