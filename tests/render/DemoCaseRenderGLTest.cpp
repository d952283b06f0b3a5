// The bundled demo case (real TotalSegmentator CT and 40 meshes) renders in every mode with no
// GL error, matches the CPU reference at the GPU's sampling, and matches the stored golden image
// (a regression check only; the accuracy checks are the reference comparisons). A failing or
// missing golden writes the new image and a diff under <build>/test-output/.
#include <QImage>
#include <QtTest>

#include "DemoCase.h"
#include "GlRenderHarness.h"
#include "TestData.h"

using namespace diaphane;

namespace {

constexpr glm::ivec2 kSize{160, 90};

std::vector<std::uint8_t> loadPng(const QString& path) {
  QImage image(path);
  if (image.isNull()) return {};
  image = image.convertToFormat(QImage::Format_RGBA8888);
  return {image.constBits(), image.constBits() + image.sizeInBytes()};
}

}  // namespace

class DemoCaseRenderGLTest : public QObject {
  Q_OBJECT

  std::unique_ptr<test::GlRenderHarness> harness_;
  Case demo_;
  Camera camera_;

 private slots:
  void initTestCase() {
    harness_ = std::make_unique<test::GlRenderHarness>();
    if (!harness_->isValid()) QSKIP(("no usable GL 4.5: " + harness_->error()).c_str());
    demo_ = test::openDemoCase();
    camera_ =
        *Camera::named("anterior", demo_.sceneBounds(), static_cast<double>(kSize.x) / kSize.y);
    harness_->setCase(demo_);
  }

  void everyModeRendersAndMatchesTheReference() {
    for (const RenderMode mode :
         {RenderMode::MeshesOnly, RenderMode::Hybrid, RenderMode::VolumeOnly,
          RenderMode::MaximumIntensity, RenderMode::DepthComplexity}) {
      VisualState state = demo_.visualState;
      state.renderMode = mode;
      const test::GlFrame frame = harness_->render(state, camera_, kSize);
      QCOMPARE(frame.statistics.glErrors, 0U);
      const auto expected =
          harness_->referenceAtGpuSampling(state, camera_, kSize).toRgba8TopDown();
      bool passed = false;
      const std::string name = std::string("demo-") + renderModeName(mode);
      // The bar: >= 99.9 % of pixels within 1 LSB, and p99.9 <= 2 LSB. The maximum is not
      // bounded on real meshes: where a pixel centre falls on a silhouette edge, the GPU's fill
      // rule and the reference's double-precision ray test can disagree about one fragment
      // (measured on llvmpipe: a handful of the 14 400 pixels, up to 38 LSB; 99.96 % within 1 LSB).
      // RMSE < 1.5 LSB: a count off by one moves a heat-map colour far (measured RMSE 0.97).
      const auto difference = test::compareAndKeep(name, frame, expected, passed, 255, 0.999);
      passed = passed && difference.percentile999 <= 2 && difference.rmse < 1.5;
      qInfo("%s: %s", name.c_str(), difference.summary().c_str());
      QVERIFY2(passed, (name + ": " + difference.summary()).c_str());
    }
  }

  void hybridMatchesTheGoldenImage() {
    const test::GlFrame frame = harness_->render(demo_.visualState, camera_, kSize);
    const QString golden =
        QStringLiteral(DIAPHANE_SOURCE_DIR "/tests/render/golden/demo-hybrid-160x90.png");
    const std::vector<std::uint8_t> stored = loadPng(golden);
    if (stored.size() != frame.rgba.size()) {
      const std::string written = test::testOutputFolder() + "/demo-hybrid-160x90.png";
      test::writePng(written, frame.size, frame.rgba);
      QFAIL(qPrintable("no usable golden image " + golden + "; the new image is " +
                       QString::fromStdString(written)));
    }
    bool passed = false;
    // Regression tolerance: another Mesa or GPU may round a few values differently.
    const auto difference =
        test::compareAndKeep("demo-hybrid-golden", frame, stored, passed, 2, 0.999);
    QVERIFY2(passed, difference.summary().c_str());
  }
};

QTEST_MAIN(DemoCaseRenderGLTest)
#include "DemoCaseRenderGLTest.moc"
