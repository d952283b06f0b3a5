// Desktop stereo on the demo case (real CT and 40 meshes): the two eyes are rendered with cameras
// offset along the right axis (StereoRig), each eye of a side-by-side or anaglyph frame is
// exactly the mono frame rendered from that eye, and each eye matches the CPU reference at the
// GPU's sampling, so transparency stays exact in stereo.
#include <QtTest>
#include <algorithm>

#include "DemoCase.h"
#include "GlRenderHarness.h"
#include "render/StereoCompositor.h"

using namespace diaphane;

namespace {

constexpr glm::ivec2 kSize{161, 90};  // odd: the last column of a side-by-side frame is background
constexpr double kInterpupillaryMm = 63.0;

// The pixels of columns [x0, x0 + width) of a top-down RGBA8 frame.
std::vector<std::uint8_t> columns(const test::GlFrame& frame, int x0, int width) {
  std::vector<std::uint8_t> out;
  for (int y = 0; y < frame.size.y; ++y) {
    const auto row = frame.rgba.begin() + 4 * (static_cast<std::ptrdiff_t>(y) * frame.size.x + x0);
    out.insert(out.end(), row, row + 4 * width);
  }
  return out;
}

std::size_t differingPixels(const std::vector<std::uint8_t>& a,
                            const std::vector<std::uint8_t>& b) {
  std::size_t count = 0;
  for (std::size_t i = 0; i + 3 < a.size(); i += 4) {
    if (!std::equal(a.begin() + static_cast<std::ptrdiff_t>(i),
                    a.begin() + static_cast<std::ptrdiff_t>(i + 3),
                    b.begin() + static_cast<std::ptrdiff_t>(i))) {
      ++count;
    }
  }
  return count;
}

}  // namespace

class StereoGLTest : public QObject {
  Q_OBJECT

  std::unique_ptr<test::GlRenderHarness> harness_;
  Case demo_;
  Camera camera_;

  // A stereo frame of the demo case in `mode`, and the mono frame of each of its eyes.
  struct StereoAndEyes {
    glm::ivec2 eyeSize;
    test::GlFrame stereo;
    test::GlFrame left;
    test::GlFrame right;
  };
  StereoAndEyes renderWithEyes(render::StereoMode mode) {
    StereoAndEyes frames;
    frames.eyeSize = render::StereoCompositor::eyeSize(mode, kSize);
    const EyeView left = eye(Eye::Left, frames.eyeSize);
    const EyeView right = eye(Eye::Right, frames.eyeSize);
    frames.stereo = harness_->renderStereo(demo_.visualState, left, right, mode, kSize);
    frames.left = harness_->render(demo_.visualState, left.view, left.projection, frames.eyeSize);
    frames.right =
        harness_->render(demo_.visualState, right.view, right.projection, frames.eyeSize);
    return frames;
  }

  [[nodiscard]] EyeView eye(Eye which, glm::ivec2 eyeSize,
                            double interpupillaryMm = kInterpupillaryMm) const {
    return StereoRig::eye(camera_, which, interpupillaryMm,
                          static_cast<double>(eyeSize.x) / eyeSize.y, demo_.sceneBounds());
  }

 private slots:
  void initTestCase() {
    harness_ = std::make_unique<test::GlRenderHarness>();
    if (!harness_->isValid()) QSKIP(("no usable GL 4.5: " + harness_->error()).c_str());
    demo_ = test::openDemoCase();
    camera_ =
        *Camera::named("anterior", demo_.sceneBounds(), static_cast<double>(kSize.x) / kSize.y);
    harness_->setCase(demo_);
  }

  void sideBySideHalvesAreEachEyesMonoFrame() {
    const auto [eyeSize, stereo, monoLeft, monoRight] =
        renderWithEyes(render::StereoMode::SideBySide);
    QCOMPARE(eyeSize, glm::ivec2(80, 90));
    QCOMPARE(stereo.statistics.glErrors, 0U);
    QVERIFY(columns(stereo, 0, eyeSize.x) == monoLeft.rgba);
    QVERIFY(columns(stereo, eyeSize.x, eyeSize.x) == monoRight.rgba);
    const std::vector<std::uint8_t> lastColumn = columns(stereo, 2 * eyeSize.x, 1);
    for (std::size_t i = 0; i < lastColumn.size(); i += 4) {
      QVERIFY(lastColumn[i] == 0 && lastColumn[i + 1] == 0 && lastColumn[i + 2] == 0);
    }
    // The eyes see the case from different places: many pixels differ between them.
    QVERIFY2(differingPixels(monoLeft.rgba, monoRight.rgba) > 200,
             qPrintable(QString::number(differingPixels(monoLeft.rgba, monoRight.rgba))));
  }

  void anaglyphChannelsAreEachEyesMonoFrame() {
    const auto [eyeSize, stereo, monoLeft, monoRight] =
        renderWithEyes(render::StereoMode::Anaglyph);
    QCOMPARE(eyeSize, kSize);
    QCOMPARE(stereo.statistics.glErrors, 0U);
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < stereo.rgba.size(); i += 4) {
      if (stereo.rgba[i] != monoLeft.rgba[i] || stereo.rgba[i + 1] != monoRight.rgba[i + 1] ||
          stereo.rgba[i + 2] != monoRight.rgba[i + 2]) {
        ++mismatches;
      }
    }
    QCOMPARE(mismatches, std::size_t{0});
  }

  // With no distance between the eyes, both are the mono camera.
  void zeroDistanceGivesTwoEqualEyes() {
    const glm::ivec2 eyeSize =
        render::StereoCompositor::eyeSize(render::StereoMode::SideBySide, kSize);
    const test::GlFrame stereo = harness_->renderStereo(
        demo_.visualState, eye(Eye::Left, eyeSize, 0.0), eye(Eye::Right, eyeSize, 0.0),
        render::StereoMode::SideBySide, kSize);
    QVERIFY(columns(stereo, 0, eyeSize.x) == columns(stereo, eyeSize.x, eyeSize.x));
    const glm::dmat4 monoProjection =
        camera_.projection(static_cast<double>(eyeSize.x) / eyeSize.y, demo_.sceneBounds());
    QVERIFY(columns(stereo, 0, eyeSize.x) ==
            harness_->render(demo_.visualState, camera_.view(), monoProjection, eyeSize).rgba);
  }

  // Each eye against the CPU reference, at the demo test's bar (DemoCaseRenderGLTest).
  void eachEyeMatchesTheReference() {
    const glm::ivec2 eyeSize =
        render::StereoCompositor::eyeSize(render::StereoMode::SideBySide, kSize);
    for (const Eye which : {Eye::Left, Eye::Right}) {
      const EyeView view = eye(which, eyeSize);
      const auto check = harness_->compareWithReference(
          which == Eye::Left ? "stereo-left" : "stereo-right", demo_.visualState, view.view,
          view.projection, eyeSize, {}, 255, 0.999);
      qInfo("%s", check.summary.c_str());
      QCOMPARE(check.glErrors, 0U);
      QVERIFY2(check.passed, check.summary.c_str());
    }
  }
};

QTEST_MAIN(StereoGLTest)
#include "StereoGLTest.moc"
