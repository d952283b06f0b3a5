// A frame rendered in pieces (HybridRenderer::beginFrame, then advanceFrame with a small slice)
// is the frame render() gives, bit for bit, with the same figures: in every mode, with lists
// long enough to be sorted in place, with the node buffer growing and the budget fallback in
// the middle, with every segment opaque, and when a frame is dropped half-way for another.
// Between the pieces another renderer draws in the same context.
#include <QtTest>
#include <memory>
#include <vector>

#include "DemoCase.h"
#include "GlRenderHarness.h"
#include "SyntheticScenes.h"
#include "TestGlContext.h"
#include "model/StereoRig.h"
#include "render/HybridRenderer.h"
#include "render/OffscreenFramebuffer.h"
#include "render/OffscreenGlContext.h"
#include "render/StereoCompositor.h"

using namespace diaphane;

namespace {

constexpr glm::ivec2 kSize{96, 72};
// Small enough that every pass of these scenes takes several pieces on llvmpipe (at 1 ms, the
// nested spheres' MIP frame fitted in three once the march got cheaper). Not 0: a slice of no
// time draws one triangle, and the demo's 211 k would take as many slices.
constexpr double kSliceMs = 0.3;

struct Frame {
  std::vector<std::uint8_t> rgba;
  render::FrameStatistics statistics;
  int advances = 0;
};

glm::dmat4 projectionOf(const Case& scene, const Camera& camera) {
  return camera.projection(static_cast<double>(kSize.x) / kSize.y, scene.sceneBounds());
}

}  // namespace

class IncrementalFrameGLTest : public QObject {
  Q_OBJECT

  std::unique_ptr<render::OffscreenGlContext> context_;
  QOpenGLFunctions_4_5_Core* gl_ = nullptr;

  static render::RendererSettings everyFrameRendered(render::RendererSettings settings = {}) {
    settings.reuseUnchangedFrames = false;
    settings.reuseUnchangedLists = false;
    return settings;
  }

  Frame whole(const Case& scene, const VisualState& state, const Camera& camera,
              const render::RendererSettings& settings) {
    render::HybridRenderer renderer;
    renderer.setSettings(settings);
    renderer.setCase(scene);
    render::OffscreenFramebuffer target(*gl_, kSize);
    renderer.render(state, camera.view(), projectionOf(scene, camera), target.id(), kSize);
    return {target.readRgba8TopDown(), renderer.statistics(), 1};
  }

  // Runs the renderer's frame in progress to its end, one slice at a time, with `other` drawing
  // a frame of its own in the same context between the slices.
  static int finishInSlices(render::HybridRenderer& renderer, render::HybridRenderer* other,
                            const Case* otherScene, GLuint otherTarget) {
    int advances = 0;
    while (!renderer.advanceFrame(kSliceMs)) {
      ++advances;
      if (other != nullptr) {
        other->render(otherScene->visualState, test::frontCamera().view(),
                      projectionOf(*otherScene, test::frontCamera()), otherTarget, kSize);
      }
      if (advances > 100000) return advances;  // never ends: the test fails on the count
    }
    return advances + 1;
  }

  Frame inPieces(const Case& scene, const VisualState& state, const Camera& camera,
                 const render::RendererSettings& settings) {
    render::HybridRenderer renderer;
    renderer.setSettings(settings);
    renderer.setCase(scene);
    const Case other = test::crossingBars();
    render::HybridRenderer disturber;
    disturber.setCase(other);
    render::OffscreenFramebuffer otherTarget(*gl_, kSize);
    render::OffscreenFramebuffer target(*gl_, kSize);
    renderer.beginFrame(state, camera.view(), projectionOf(scene, camera), target.id(), kSize);
    const int advances = finishInSlices(renderer, &disturber, &other, otherTarget.id());
    return {target.readRgba8TopDown(), renderer.statistics(), advances};
  }

  void expectSame(const Frame& pieces, const Frame& whole) {
    QVERIFY2(pieces.advances > 3, qPrintable(QString("only %1 slices").arg(pieces.advances)));
    bool passed = true;
    const char* tag = QTest::currentDataTag();
    const std::string name =
        std::string("pieces-") + QTest::currentTestFunction() + (tag ? std::string("-") + tag : "");
    const auto difference = test::compareAndKeep(name, {kSize, pieces.rgba, pieces.statistics},
                                                 whole.rgba, passed, 0, 1.0);
    QVERIFY2(pieces.rgba == whole.rgba,
             qPrintable("the frame in pieces differs from the whole frame: " +
                        QString::fromStdString(difference.summary())));
    QCOMPARE(pieces.statistics.fragments, whole.statistics.fragments);
    QCOMPARE(pieces.statistics.fragmentsNeeded, whole.statistics.fragmentsNeeded);
    QCOMPARE(pieces.statistics.maxListLength, whole.statistics.maxListLength);
    QCOMPARE(pieces.statistics.attempts, whole.statistics.attempts);
    QCOMPARE(pieces.statistics.fallbackActive, whole.statistics.fallbackActive);
    QVERIFY(pieces.statistics.omittedSegments == whole.statistics.omittedSegments);
    QCOMPARE(pieces.statistics.glErrors, 0U);
    QCOMPARE(whole.statistics.glErrors, 0U);
  }

 private slots:
  void initTestCase() {
    const std::string missing = test::openTestGlContext(context_, gl_);
    if (!missing.empty()) QSKIP(missing.c_str());
  }

  void piecesGiveTheWholeFrame_data() {
    QTest::addColumn<int>("scene");
    QTest::addColumn<int>("mode");
    QTest::addColumn<float>("opacity");  // every segment's; 0: as the scene has it
    const int hybrid = static_cast<int>(RenderMode::Hybrid);
    QTest::newRow("nested spheres, hybrid") << 0 << hybrid << 0.0F;
    QTest::newRow("nested spheres, opaque surfaces") << 0 << hybrid << 1.0F;
    QTest::newRow("nested spheres, depth complexity")
        << 0 << static_cast<int>(RenderMode::DepthComplexity) << 0.0F;
    QTest::newRow("nested spheres, mip")
        << 0 << static_cast<int>(RenderMode::MaximumIntensity) << 0.0F;
    QTest::newRow("nested spheres, volume")
        << 0 << static_cast<int>(RenderMode::VolumeOnly) << 0.0F;
    QTest::newRow("crossing bars") << 1 << hybrid << 0.0F;
    QTest::newRow("120 planes: long lists sorted in place, the buffer grows")
        << 2 << static_cast<int>(RenderMode::MeshesOnly) << 0.0F;
    QTest::newRow("demo case") << 3 << hybrid << 0.0F;
  }
  void piecesGiveTheWholeFrame() {
    QFETCH(int, scene);
    QFETCH(int, mode);
    QFETCH(float, opacity);
    const Case shown = scene == 0   ? test::nestedSpheres()
                       : scene == 1 ? test::crossingBars()
                       : scene == 2 ? test::planeStack(120, 0.05F)
                                    : test::openDemoCase();
    VisualState state = shown.visualState;
    state.renderMode = static_cast<RenderMode>(mode);
    if (opacity > 0.0F) {
      for (SegmentAppearance& look : state.segments) look.opacity = opacity;
    }
    const Camera camera = scene == 3 ? *Camera::named("anterior", shown.sceneBounds(), 4.0 / 3.0)
                                     : test::frontCamera();
    const render::RendererSettings settings = everyFrameRendered();
    const Frame expected = whole(shown, state, camera, settings);
    const Frame pieces = inPieces(shown, state, camera, settings);
    expectSame(pieces, expected);
    if (scene == 2) QVERIFY(expected.statistics.attempts > 1);
    if (opacity >= 1.0F) QVERIFY(pieces.statistics.opaqueSurfacesOnly);
  }

  // Past the node budget whole segments are left out; counting them goes in pieces too.
  void theBudgetFallbackInPiecesLeavesOutTheSameSegments() {
    const Case shown = test::planeStack(40, 0.3F);
    render::RendererSettings tiny = everyFrameRendered();
    tiny.nodeBudgetBytes = 12ULL * 8000;  // about 8000 nodes: a few planes at this size
    const Frame expected = whole(shown, shown.visualState, test::frontCamera(), tiny);
    QVERIFY(expected.statistics.fallbackActive);
    QVERIFY(!expected.statistics.omittedSegments.empty());
    expectSame(inPieces(shown, shown.visualState, test::frontCamera(), tiny), expected);
  }

  // A frame dropped half-way, in its list pass or in its resolve, leaves nothing behind: the
  // next frame, and the dropped one begun again, are the whole frames.
  void aDroppedFrameLeavesNothingBehind_data() {
    QTest::addColumn<int>("advancesBeforeDrop");
    QTest::newRow("in the list pass") << 2;
    QTest::newRow("later") << 12;
  }
  void aDroppedFrameLeavesNothingBehind() {
    QFETCH(int, advancesBeforeDrop);
    const Case shown = test::planeStack(60, 0.1F);
    const render::RendererSettings reuse;  // kept frames and lists allowed, as in the window
    const Camera near = test::frontCamera(240.0);
    const Camera far = test::frontCamera(330.0);
    const Frame nearWhole = whole(shown, shown.visualState, near, everyFrameRendered());
    const Frame farWhole = whole(shown, shown.visualState, far, everyFrameRendered());
    render::HybridRenderer renderer;
    renderer.setSettings(reuse);
    renderer.setCase(shown);
    render::OffscreenFramebuffer target(*gl_, kSize);
    for (const auto& [first, second, expected] :
         {std::tuple{&near, &far, &farWhole}, std::tuple{&far, &near, &nearWhole}}) {
      renderer.beginFrame(shown.visualState, first->view(), projectionOf(shown, *first),
                          target.id(), kSize);
      for (int i = 0; i < advancesBeforeDrop; ++i) {
        if (renderer.advanceFrame(kSliceMs)) break;
      }
      renderer.beginFrame(shown.visualState, second->view(), projectionOf(shown, *second),
                          target.id(), kSize);
      (void)finishInSlices(renderer, nullptr, nullptr, 0);
      QVERIFY2(target.readRgba8TopDown() == expected->rgba,
               "the frame after a dropped one differs");
      QCOMPARE(renderer.statistics().glErrors, 0U);
    }
    // The one dropped last, begun again with the lists it may have kept: the whole frame.
    renderer.beginFrame(shown.visualState, far.view(), projectionOf(shown, far), target.id(),
                        kSize);
    (void)finishInSlices(renderer, nullptr, nullptr, 0);
    QVERIFY(target.readRgba8TopDown() == farWhole.rgba);
  }

  // Both eyes of a stereo pair in pieces: the pair render() gives.
  void aStereoPairInPiecesIsTheWholePair_data() {
    QTest::addColumn<int>("mode");
    QTest::newRow("anaglyph") << static_cast<int>(render::StereoMode::Anaglyph);
    QTest::newRow("side by side") << static_cast<int>(render::StereoMode::SideBySide);
  }
  void aStereoPairInPiecesIsTheWholePair() {
    QFETCH(int, mode);
    const auto stereoMode = static_cast<render::StereoMode>(mode);
    const Case shown = test::nestedSpheres();
    const glm::ivec2 eye = render::StereoCompositor::eyeSize(stereoMode, kSize);
    const double aspect = static_cast<double>(eye.x) / eye.y;
    const EyeView left =
        StereoRig::eye(test::frontCamera(), Eye::Left, 64.0, aspect, shown.sceneBounds());
    const EyeView right =
        StereoRig::eye(test::frontCamera(), Eye::Right, 64.0, aspect, shown.sceneBounds());
    render::HybridRenderer renderer;
    renderer.setSettings(everyFrameRendered());
    renderer.setCase(shown);
    render::StereoCompositor stereo(*gl_);
    render::OffscreenFramebuffer whole(*gl_, kSize);
    stereo.render(renderer, shown.visualState, left, right, stereoMode, whole.id(), kSize);
    render::OffscreenFramebuffer pieces(*gl_, kSize);
    stereo.beginPair(renderer, shown.visualState, left, right, stereoMode, pieces.id(), kSize);
    QVERIFY(stereo.pairInProgress());
    int advances = 1;
    while (!stereo.advancePair(kSliceMs)) ++advances;
    QVERIFY(advances > 3);
    QVERIFY(!stereo.pairInProgress());
    QVERIFY2(pieces.readRgba8TopDown() == whole.readRgba8TopDown(), "the pair in pieces differs");
  }

  void progressClimbsToOne() {
    const Case shown = test::nestedSpheres();
    render::HybridRenderer renderer;
    renderer.setSettings(everyFrameRendered());
    renderer.setCase(shown);
    render::OffscreenFramebuffer target(*gl_, kSize);
    renderer.beginFrame(shown.visualState, test::frontCamera().view(),
                        projectionOf(shown, test::frontCamera()), target.id(), kSize);
    QVERIFY(renderer.frameInProgress());
    double last = renderer.frameProgress();
    QVERIFY(last >= 0.0 && last < 1.0);
    while (!renderer.advanceFrame(kSliceMs)) {
      const double now = renderer.frameProgress();
      QVERIFY2(now >= last && now <= 1.0, qPrintable(QString("%1 after %2").arg(now).arg(last)));
      last = now;
    }
    QVERIFY(!renderer.frameInProgress());
    QCOMPARE(renderer.frameProgress(), 1.0);
  }
};

QTEST_MAIN(IncrementalFrameGLTest)
#include "IncrementalFrameGLTest.moc"
