// The GL renderer's list handling and tools: order independence, growth of the node buffer and
// re-render of the same frame, the split over several SSBO bindings, the budget fallback, and
// every tool and mode against the CPU reference at the GPU's sampling (max 2 LSB, >= 99.9 % of
// pixels within 1 LSB; see HybridRendererAccuracyGLTest for why).
#include <QtTest>
#include <algorithm>
#include <random>

#include "GlRenderHarness.h"
#include "SyntheticScenes.h"
#include "TestData.h"
#include "io/CaseLoader.h"

using namespace diaphane;
using diaphane::test::GlRenderHarness;

namespace {

constexpr glm::ivec2 kSize{80, 60};

}  // namespace

class HybridRendererBehaviourGLTest : public QObject {
  Q_OBJECT

  std::unique_ptr<GlRenderHarness> harness_;

  void expectSameAsReference(const std::string& name, const VisualState& state,
                             const render::RendererSettings& settings = {}, int maxAbs = 2,
                             double within1 = 0.999) {
    const auto check = harness_->compareWithReference(name, state, test::frontCamera(), kSize,
                                                      settings, maxAbs, within1);
    QCOMPARE(check.glErrors, 0U);
    QVERIFY2(check.passed, check.summary.c_str());
  }

 private slots:
  void initTestCase() {
    harness_ = std::make_unique<GlRenderHarness>();
    if (!harness_->isValid()) QSKIP(("no usable GL 4.5: " + harness_->error()).c_str());
  }

  // A test that failed half-way must not leave reuse on for the next one.
  void init() {
    harness_->allowFrameReuse(false);
    harness_->allowListReuse(false);
  }

  // A frame whose inputs did not change runs no pass and gives the same pixels, in any mode and
  // into a new target; any change of the state, camera, size or settings renders again.
  void anUnchangedFrameIsNotRenderedAgain_data() {
    QTest::addColumn<int>("mode");
    QTest::newRow("hybrid") << static_cast<int>(RenderMode::Hybrid);
    QTest::newRow("depth complexity") << static_cast<int>(RenderMode::DepthComplexity);
    QTest::newRow("mip") << static_cast<int>(RenderMode::MaximumIntensity);
  }
  void anUnchangedFrameIsNotRenderedAgain() {
    QFETCH(int, mode);
    const Case scene = test::nestedSpheres();
    harness_->setCase(scene);
    harness_->allowFrameReuse(true);
    VisualState state = scene.visualState;
    state.renderMode = static_cast<RenderMode>(mode);
    const test::GlFrame first = harness_->render(state, test::frontCamera(), kSize);
    QVERIFY(!first.statistics.reusedPreviousFrame);
    const test::GlFrame again = harness_->render(state, test::frontCamera(), kSize);
    QVERIFY(again.statistics.reusedPreviousFrame);
    QCOMPARE(again.statistics.totalGpuMs, 0.0);
    QCOMPARE(again.statistics.fragments, first.statistics.fragments);
    QVERIFY2(again.rgba == first.rgba, "a reused frame differs from the one it reuses");
    // Each input, changed alone, renders a new frame; setting it back renders again (the kept
    // frame is the last one).
    VisualState faded = state;
    faded.segments[0].opacity = 0.2F;
    QVERIFY(!harness_->render(faded, test::frontCamera(), kSize).statistics.reusedPreviousFrame);
    QVERIFY(!harness_->render(state, test::frontCamera(), kSize).statistics.reusedPreviousFrame);
    QVERIFY(
        !harness_->render(state, test::frontCamera(301.0), kSize).statistics.reusedPreviousFrame);
    QVERIFY(!harness_->render(state, test::frontCamera(), kSize + glm::ivec2(8, 0))
                 .statistics.reusedPreviousFrame);
    render::RendererSettings finer;
    finer.stepMm = 0.25;
    QVERIFY(
        !harness_->render(state, test::frontCamera(), kSize, finer).statistics.reusedPreviousFrame);
    const test::GlFrame back = harness_->render(state, test::frontCamera(), kSize);
    QVERIFY(!back.statistics.reusedPreviousFrame);
    QVERIFY(back.rgba == first.rgba);
    // Switched off, the same inputs run every pass again.
    render::RendererSettings always;
    always.reuseUnchangedFrames = false;
    QVERIFY(!harness_->render(state, test::frontCamera(), kSize, always)
                 .statistics.reusedPreviousFrame);
    // A new case forgets the kept frame.
    harness_->setCase(scene);
    QVERIFY(!harness_->render(state, test::frontCamera(), kSize).statistics.reusedPreviousFrame);
    harness_->allowFrameReuse(false);
  }

  // A classification transparent at every HU is not marched, and the image is bit-identical to
  // marching it: with a transparent TF, with the TF off and a greyscale opacity of 0, and not
  // in MIP (whose table is not about opacity).
  void aTransparentVolumeIsNotMarched_data() {
    QTest::addColumn<bool>("transferFunction");
    QTest::newRow("transfer function at opacity 0") << true;
    QTest::newRow("greyscale at opacity 0") << false;
  }
  void aTransparentVolumeIsNotMarched() {
    QFETCH(bool, transferFunction);
    const Case scene = test::nestedSpheres();
    harness_->setCase(scene);
    VisualState state = scene.visualState;
    if (transferFunction) {
      test::useConstantTransferFunction(state, {1.0F, 0.5F, 0.2F}, 0.0F);
    } else {
      state.transferFunction.enabled = false;
      state.transferFunction.greyscaleOpacity = 0.0F;
    }
    render::RendererSettings marching;
    marching.skipTransparentVolume = false;
    const test::GlFrame marched = harness_->render(state, test::frontCamera(), kSize, marching);
    const test::GlFrame skipped = harness_->render(state, test::frontCamera(), kSize);
    QVERIFY(marched.statistics.volumeMarched);
    QVERIFY(!skipped.statistics.volumeMarched);
    const reference::ImageDifference difference =
        reference::ImageDifference::between(marched.rgba, skipped.rgba);
    QVERIFY2(difference.maxAbs == 0, qPrintable(QString::fromStdString(difference.summary())));
    // An opaque-enough table is marched as before.
    const test::GlFrame visible = harness_->render(scene.visualState, test::frontCamera(), kSize);
    QVERIFY(visible.statistics.volumeMarched);
    VisualState mip = state;
    mip.renderMode = RenderMode::MaximumIntensity;
    QVERIFY(harness_->render(mip, test::frontCamera(), kSize).statistics.volumeMarched);
  }

  // With the camera and the meshes unchanged, a change of the volume's inputs (window, transfer
  // function, colour adjustment, shading, background, step) resolves the kept lists again, and
  // the image is bit-identical to building them anew; a change of anything the lists depend on
  // builds them again.
  // With every segment opaque, the nearest surfaces (OpaqueSurfacePass) are kept the same way.
  void listsAreKeptWhenOnlyTheVolumeChanges_data() {
    QTest::addColumn<bool>("opaque");
    QTest::newRow("lists") << false;
    QTest::newRow("opaque surfaces") << true;
  }
  void listsAreKeptWhenOnlyTheVolumeChanges() {
    QFETCH(bool, opaque);
    const Case scene = test::nestedSpheres();
    harness_->setCase(scene);
    harness_->allowListReuse(true);
    VisualState state = scene.visualState;
    if (opaque) {  // the innermost sphere alone, opaque, in the volume that shows around it
      for (SegmentAppearance& look : state.segments) look.visible = false;
      state.segments[0] = {state.segments[0].color, 1.0F, true};
    }
    const test::GlFrame first = harness_->render(state, test::frontCamera(), kSize);
    QVERIFY(!first.statistics.listsReused);
    QCOMPARE(first.statistics.opaqueSurfacesOnly, opaque);
    render::RendererSettings rebuild;
    rebuild.reuseUnchangedLists = false;
    const auto expectKeptAndIdentical = [&](const char* what, const VisualState& changed,
                                            render::RendererSettings settings) {
      const test::GlFrame kept = harness_->render(changed, test::frontCamera(), kSize, settings);
      QVERIFY2(kept.statistics.listsReused, what);
      QCOMPARE(kept.statistics.listPassMs, 0.0);
      QCOMPARE(kept.statistics.fragments, first.statistics.fragments);
      settings.reuseUnchangedLists = false;
      const test::GlFrame built = harness_->render(changed, test::frontCamera(), kSize, settings);
      QVERIFY2(!built.statistics.listsReused, what);
      QVERIFY2(kept.rgba == built.rgba, what);
      QVERIFY2(kept.rgba != first.rgba, what);                    // the change shows
      (void)harness_->render(state, test::frontCamera(), kSize);  // the lists of `state` again
    };
    VisualState changed = state;
    changed.windowing.width *= 0.5;
    expectKeptAndIdentical("window", changed, {});
    changed = state;
    changed.transferFunction.points.back().rgba.a = 0.6F;
    expectKeptAndIdentical("transfer function", changed, {});
    changed = state;
    changed.colorAdjustment.hueDegrees = 90.0;
    changed.gradientShading = true;
    changed.background = {0.1F, 0.2F, 0.3F};
    expectKeptAndIdentical("colour, shading and background", changed, {});
    render::RendererSettings finer;
    finer.stepMm = 0.3;
    expectKeptAndIdentical("step", state, finer);
    if (opaque) {  // built again from the same inputs as the lists (below): the camera, say
      (void)harness_->render(state, test::frontCamera(), kSize);
      const test::GlFrame moved = harness_->render(state, test::frontCamera(301.0), kSize);
      QVERIFY(!moved.statistics.listsReused && moved.statistics.opaqueSurfacesOnly);
      return;
    }
    // Each input of the lists, changed alone, builds them again.
    const auto expectBuilt = [&](const char* what, const VisualState& changedLists,
                                 const Camera& camera, glm::ivec2 size) {
      (void)harness_->render(state, test::frontCamera(), kSize);
      QVERIFY2(!harness_->render(changedLists, camera, size).statistics.listsReused, what);
    };
    expectBuilt("camera", state, test::frontCamera(301.0), kSize);
    expectBuilt("size", state, test::frontCamera(), kSize + glm::ivec2(8, 0));
    changed = state;
    changed.segments[1].opacity = 0.5F;
    expectBuilt("opacity", changed, test::frontCamera(), kSize);
    changed = state;
    changed.segments[2].color = {1.0F, 1.0F, 0.0F};
    expectBuilt("colour", changed, test::frontCamera(), kSize);
    changed = state;
    changed.segments[0].visible = false;
    expectBuilt("visibility", changed, test::frontCamera(), kSize);
    changed = state;
    changed.roi.enabled = true;
    changed.roi.clipMeshes = true;
    changed.roi.halfSize = glm::dvec3(20.0);
    expectBuilt("roi clipping", changed, test::frontCamera(), kSize);
    changed = state;
    changed.renderMode = RenderMode::DepthComplexity;
    expectBuilt("mode without pre-pass", changed, test::frontCamera(), kSize);
    harness_->allowListReuse(false);
  }

  // Lists longer than the local sort are sorted in place; the resolve writes their new heads
  // back, so kept lists stay whole however often they are resolved again.
  void longListsStayWholeWhenKept() {
    const Case scene = test::planeStack(100, 0.06F);
    harness_->setCase(scene);
    harness_->allowListReuse(true);
    VisualState state = scene.visualState;
    const test::GlFrame first = harness_->render(state, test::frontCamera(), kSize);
    QVERIFY(first.statistics.maxListLength >= 100);
    for (const glm::vec3 background :
         {glm::vec3(0.2F, 0.1F, 0.0F), glm::vec3(0.0F, 0.3F, 0.6F), glm::vec3(0.0F)}) {
      state.background = background;
      const test::GlFrame kept = harness_->render(state, test::frontCamera(), kSize);
      QVERIFY(kept.statistics.listsReused);
      QCOMPARE(kept.statistics.maxListLength, first.statistics.maxListLength);
      render::RendererSettings rebuild;
      rebuild.reuseUnchangedLists = false;
      const test::GlFrame built = harness_->render(state, test::frontCamera(), kSize, rebuild);
      QVERIFY(kept.rgba == built.rgba);
      (void)harness_->render(state, test::frontCamera(), kSize);  // kept again, resolved once more
    }
    QVERIFY(harness_->render(state, test::frontCamera(), kSize).rgba == first.rgba);
    harness_->allowListReuse(false);
  }

  // The local sort's size only decides which lists are sorted in local arrays and which in
  // place; the order, and so the image, is the same.
  void localSortSizeDoesNotChangeTheImage_data() {
    QTest::addColumn<int>("planes");
    QTest::newRow("nested spheres, short lists") << 0;
    QTest::newRow("40 planes") << 40;
    QTest::newRow("100 planes") << 100;
  }
  void localSortSizeDoesNotChangeTheImage() {
    QFETCH(int, planes);
    const Case scene = planes == 0 ? test::nestedSpheres() : test::planeStack(planes, 0.05F);
    harness_->setCase(scene);
    render::RendererSettings fixed;
    fixed.localSortCapacity = 64;
    const test::GlFrame reference =
        harness_->render(scene.visualState, test::frontCamera(), kSize, fixed);
    QCOMPARE(reference.statistics.localSortCapacity, 64);
    for (const int capacity : {16, 32, 128}) {
      fixed.localSortCapacity = capacity;
      const test::GlFrame frame =
          harness_->render(scene.visualState, test::frontCamera(), kSize, fixed);
      QCOMPARE(frame.statistics.localSortCapacity, capacity);
      QVERIFY2(frame.rgba == reference.rgba, qPrintable(QString("local sort %1").arg(capacity)));
    }
    const test::GlFrame automatic = harness_->render(scene.visualState, test::frontCamera(), kSize);
    QCOMPARE(automatic.statistics.localSortCapacity, 64);
    QVERIFY(automatic.rgba == reference.rgba);
  }

  // With every drawn segment opaque no list is built: the depth test keeps the nearest fragment.
  // The image equals the list path's wherever two surfaces are farther apart than the depth
  // buffer resolves (where they are not, the lists order by t and the depth test by window z);
  // these scenes, the demo's real meshes included, have no such pixel, so they must be equal.
  void opaqueMeshesNeedNoLists_data() {
    QTest::addColumn<QString>("scene");
    QTest::newRow("nested spheres") << QString("spheres");
    QTest::newRow("crossing bars") << QString("bars");
    QTest::newRow("demo case") << QString("demo");
  }
  void opaqueMeshesNeedNoLists() {
    QFETCH(QString, scene);
    Case shown;
    Camera camera = test::frontCamera();
    glm::ivec2 size = kSize;
    if (scene == "spheres") shown = test::nestedSpheres();
    if (scene == "bars") shown = test::crossingBars();
    if (scene == "demo") {
      Diagnostics diagnostics;
      shown = CaseLoader::open({test::repoPath("data/demo/demo.diaphane.json")}, diagnostics);
      if (!shown.volume) QSKIP("the demo case did not load");
      shown.syncAppearances();
      size = {160, 90};
      camera =
          *Camera::named("anterior", shown.sceneBounds(), static_cast<double>(size.x) / size.y);
    }
    VisualState state = shown.visualState;
    for (SegmentAppearance& look : state.segments) look.opacity = 1.0F;
    harness_->setCase(shown);
    const test::GlFrame surfaces = harness_->render(state, camera, size);
    QVERIFY(surfaces.statistics.opaqueSurfacesOnly);
    QCOMPARE(surfaces.statistics.glErrors, 0U);
    render::RendererSettings lists;
    lists.skipListsForOpaqueMeshes = false;
    const test::GlFrame listed = harness_->render(state, camera, size, lists);
    QVERIFY(!listed.statistics.opaqueSurfacesOnly);
    QVERIFY(listed.statistics.fragments > 0);
    bool passed = true;
    const auto difference = test::compareAndKeep("opaque-surfaces-" + scene.toStdString(), surfaces,
                                                 listed.rgba, passed, 0, 1.0);
    QVERIFY2(surfaces.rgba == listed.rgba, difference.summary().c_str());
    if (scene != "demo") {  // and against the CPU reference at the GPU's sampling
      const auto check = harness_->compareWithReference("opaque-reference-" + scene.toStdString(),
                                                        state, camera, size);
      QVERIFY2(check.passed, check.summary.c_str());
    }
    // One translucent segment brings the lists back.
    state.segments[0].opacity = 0.5F;
    QVERIFY(!harness_->render(state, camera, size).statistics.opaqueSurfacesOnly);
  }

  // Meshes only: the volume is never sampled, and the image equals the same case without one.
  void meshesOnlyNeverSamplesTheVolume() {
    const Case scene = test::nestedSpheres();
    Case withoutVolume = scene;
    withoutVolume.volume.reset();
    VisualState state = scene.visualState;
    state.renderMode = RenderMode::MeshesOnly;
    harness_->setCase(scene);
    const test::GlFrame meshes = harness_->render(state, test::frontCamera(), kSize);
    QVERIFY(!meshes.statistics.volumeMarched);
    harness_->setCase(withoutVolume);
    state.renderMode = RenderMode::Hybrid;
    const test::GlFrame bare = harness_->render(state, test::frontCamera(), kSize);
    QVERIFY(!bare.statistics.volumeMarched);
    QVERIFY(meshes.rgba == bare.rgba);
  }

  // With the ROI clipping the meshes, segments outside it are not drawn, and the image is
  // bit-identical to drawing them (their fragments were all discarded).
  void meshesOutsideTheRoiAreNotDrawn() {
    const Case scene = test::nestedSpheres();  // radii 12, 24, 36 mm about the origin
    harness_->setCase(scene);
    VisualState state = scene.visualState;
    state.roi.enabled = true;
    state.roi.clipMeshes = true;
    // Above the middle sphere's box (z <= 24) and inside the outer one's (z <= 36).
    state.roi.center = {0.0, 0.0, 30.0};
    state.roi.halfSize = {20.0, 20.0, 4.0};
    render::RendererSettings drawing;
    drawing.skipMeshesOutsideRoi = false;
    const test::GlFrame drawn = harness_->render(state, test::frontCamera(), kSize, drawing);
    const test::GlFrame skipped = harness_->render(state, test::frontCamera(), kSize);
    QCOMPARE(drawn.statistics.segmentsDrawn, std::size_t{3});
    QCOMPARE(skipped.statistics.segmentsDrawn, std::size_t{1});
    QVERIFY(skipped.statistics.fragments > 0);  // the outer sphere's cap is still there
    QVERIFY2(drawn.rgba == skipped.rgba, "skipping meshes outside the ROI changed the image");
    // Entirely outside every sphere's box: nothing is drawn, the same image again.
    state.roi.center = {0.0, 0.0, 45.0};
    const test::GlFrame none = harness_->render(state, test::frontCamera(), kSize);
    QCOMPARE(none.statistics.segmentsDrawn, std::size_t{0});
    QVERIFY(none.rgba == harness_->render(state, test::frontCamera(), kSize, drawing).rgba);
    // Without mesh clipping, the ROI removes nothing.
    state.roi.clipMeshes = false;
    QCOMPARE(harness_->render(state, test::frontCamera(), kSize).statistics.segmentsDrawn,
             std::size_t{3});
  }

  void shuffledDrawOrderGivesTheSameImage() {
    const Case scene = test::nestedSpheres();
    harness_->setCase(scene);
    const test::GlFrame natural = harness_->render(scene.visualState, test::frontCamera(), kSize);
    std::mt19937 random(7);
    for (int trial = 0; trial < 3; ++trial) {
      render::RendererSettings shuffled;
      shuffled.drawOrder = {0, 1, 2};
      std::shuffle(shuffled.drawOrder.begin(), shuffled.drawOrder.end(), random);
      const test::GlFrame frame =
          harness_->render(scene.visualState, test::frontCamera(), kSize, shuffled);
      QVERIFY2(frame.rgba == natural.rgba, "the image depends on the draw order");
    }
  }

  void smallCameraMovesKeepSurfaceOrder() {
    // Two planes 0.5 mm apart at 300 mm: the front one (red) must stay in front whatever the
    // small rotation; depths are linear millimetres, so 0.5 mm is far above float precision.
    Case scene;
    test::addSegment(scene, "front", test::quadMesh({0, -0.25, 0}, {30, 0, 0}, {0, 0, 30}),
                     {1, 0, 0}, 0.9F);
    test::addSegment(scene, "back", test::quadMesh({0, 0.25, 0}, {30, 0, 0}, {0, 0, 30}), {0, 0, 1},
                     0.9F);
    scene.visualState.renderMode = RenderMode::MeshesOnly;
    harness_->setCase(scene);
    for (const double angle : {-2.0, -0.5, 0.0, 0.7, 2.0}) {
      Camera camera = test::frontCamera();
      camera.position = {300.0 * std::sin(glm::radians(angle)),
                         -300.0 * std::cos(glm::radians(angle)), 1.0};
      const test::GlFrame frame = harness_->render(scene.visualState, camera, kSize);
      const std::size_t centre =
          4 * static_cast<std::size_t>(kSize.x / 2 + kSize.x * (kSize.y / 2));
      QVERIFY2(frame.rgba[centre] > frame.rgba[centre + 2],
               qPrintable(QString("angle %1: blue in front").arg(angle)));
    }
  }

  void overflowGrowsAndRendersTheSameFrame() {
    const Case scene = test::planeStack(300, 0.02F);
    harness_->setCase(scene);
    const test::GlFrame frame = harness_->render(scene.visualState, test::frontCamera(), kSize);
    QVERIFY2(frame.statistics.attempts > 1,
             "300 layers should overflow a buffer of one node per pixel");
    QCOMPARE(frame.statistics.fragments, frame.statistics.fragmentsNeeded);
    QVERIFY(frame.statistics.maxListLength >= 290);
    QVERIFY(!frame.statistics.fallbackActive);
    QCOMPARE(frame.statistics.pixelsPastLayerLimit, 0U);
    expectSameAsReference("plane-stack-300", scene.visualState);
    const test::GlFrame again = harness_->render(scene.visualState, test::frontCamera(), kSize);
    QCOMPARE(again.statistics.attempts, 1);  // sized from the previous frame
    QVERIFY(again.rgba == frame.rgba);
  }

  void deepListsMatchTheReference() {
    for (const int layers : {500, 1000}) {
      const Case scene = test::planeStack(layers, 0.004F);
      harness_->setCase(scene);
      expectSameAsReference("plane-stack-" + std::to_string(layers), scene.visualState);
    }
  }

  void pixelsPastTheLayerLimitAreCounted() {
    const Case scene = test::planeStack(4200, 0.001F);
    harness_->setCase(scene);
    const test::GlFrame frame = harness_->render(scene.visualState, test::frontCamera(), {40, 30});
    QVERIFY(frame.statistics.maxListLength > 4096);
    QVERIFY(frame.statistics.pixelsPastLayerLimit > 0);
  }

  void nodesSplitOverSeveralBindingsGiveTheSameImage() {
    const Case scene = test::planeStack(40, 0.05F);
    harness_->setCase(scene);
    const test::GlFrame single = harness_->render(scene.visualState, test::frontCamera(), kSize);
    render::RendererSettings split;
    split.maxChunkBytes = 12 * 20000;  // 20 000 nodes per binding
    (void)harness_->render(scene.visualState, test::frontCamera(), kSize, split);
    const test::GlFrame chunked =
        harness_->render(scene.visualState, test::frontCamera(), kSize, split);
    QVERIFY2(chunked.statistics.nodeChunks >= 2,
             qPrintable(QString("%1 chunk(s)").arg(chunked.statistics.nodeChunks)));
    QVERIFY(chunked.rgba == single.rgba);
  }

  void tinyBudgetLeavesOutWholeSegmentsAndSaysSo() {
    Case scene = test::planeStack(30, 0.1F);
    for (std::size_t i = 0; i < scene.visualState.segments.size(); ++i) {
      scene.visualState.segments[i].opacity = 0.05F + 0.01F * static_cast<float>(i % 7);
    }
    harness_->setCase(scene);
    render::RendererSettings tiny;
    tiny.nodeBudgetBytes = 12ULL * 8000;  // about 8000 nodes: a few planes at this size
    const test::GlFrame frame =
        harness_->render(scene.visualState, test::frontCamera(), kSize, tiny);
    QVERIFY(frame.statistics.fallbackActive);
    QVERIFY(!frame.statistics.omittedSegments.empty());
    QVERIFY(frame.statistics.fragments <= 8000);
    // Documented degradation: exactly the image with the omitted segments hidden.
    VisualState hidden = scene.visualState;
    for (const std::size_t segment : frame.statistics.omittedSegments)
      hidden.segments[segment].visible = false;
    const test::GlFrame expected = harness_->render(hidden, test::frontCamera(), kSize);
    QVERIFY(!expected.statistics.fallbackActive);
    QVERIFY2(frame.rgba == expected.rgba,
             "the fallback image is not the image without the omitted segments");
    // The most transparent go first.
    float keptMin = 1.0F, omittedMax = 0.0F;
    for (std::size_t i = 0; i < scene.visualState.segments.size(); ++i) {
      const bool omitted = std::find(frame.statistics.omittedSegments.begin(),
                                     frame.statistics.omittedSegments.end(),
                                     i) != frame.statistics.omittedSegments.end();
      const float opacity = scene.visualState.segments[i].opacity;
      if (omitted)
        omittedMax = std::max(omittedMax, opacity);
      else
        keptMin = std::min(keptMin, opacity);
    }
    QVERIFY(omittedMax <= keptMin);
  }

  void everyModeMatchesTheReference() {
    const Case scene = test::nestedSpheres();
    harness_->setCase(scene);
    for (const RenderMode mode :
         {RenderMode::MeshesOnly, RenderMode::Hybrid, RenderMode::VolumeOnly,
          RenderMode::MaximumIntensity, RenderMode::DepthComplexity}) {
      VisualState state = scene.visualState;
      state.renderMode = mode;
      expectSameAsReference(std::string("mode-") + renderModeName(mode), state);
    }
  }

  void earlyStopNeverChangesTheImage() {
    Case scene = test::nestedSpheres();
    scene.visualState.segments[0].opacity = 1.0F;  // an opaque core: most rays stop early
    harness_->setCase(scene);
    render::RendererSettings full;
    full.earlyStop = false;
    const test::GlFrame stopping = harness_->render(scene.visualState, test::frontCamera(), kSize);
    const test::GlFrame complete =
        harness_->render(scene.visualState, test::frontCamera(), kSize, full);
    QVERIFY(stopping.rgba == complete.rgba);
  }

  void paperVariantRunsAndIsWorse() {
    const Case scene = test::crossingBars();
    harness_->setCase(scene);
    render::RendererSettings paper;
    paper.paperVariant = true;
    const test::GlFrame variant =
        harness_->render(scene.visualState, test::frontCamera(), kSize, paper);
    const test::GlFrame corrected = harness_->render(scene.visualState, test::frontCamera(), kSize);
    QCOMPARE(variant.statistics.glErrors, 0U);
    const auto reference =
        harness_->referenceAtGpuSampling(scene.visualState, test::frontCamera(), kSize)
            .toRgba8TopDown();
    const auto paperError = reference::ImageDifference::between(variant.rgba, reference);
    const auto correctedError = reference::ImageDifference::between(corrected.rgba, reference);
    qInfo("paper variant: %s; corrected: %s", paperError.summary().c_str(),
          correctedError.summary().c_str());
    QVERIFY(paperError.rmse > 4.0 * std::max(correctedError.rmse, 0.25));
  }

  void heatMapCountsMatchTheCpu() {
    const Case scene = test::crossingBars();
    harness_->setCase(scene);
    VisualState state = scene.visualState;
    state.renderMode = RenderMode::DepthComplexity;
    const test::GlFrame frame = harness_->render(state, test::frontCamera(), kSize);
    const auto reference = harness_->referenceAtGpuSampling(state, test::frontCamera(), kSize);
    QCOMPARE(frame.statistics.maxListLength, reference.maxFragmentCount);
    QCOMPARE(frame.statistics.fragments, reference.totalFragments);
  }

  void everyToolChangesTheImageAsSpecified() {
    const Case scene = test::nestedSpheres();
    harness_->setCase(scene);
    const test::GlFrame plain = harness_->render(scene.visualState, test::frontCamera(), kSize);
    struct Variant {
      const char* name;
      void (*apply)(VisualState&);
    };
    const Variant variants[] = {
        {"roi-box",
         [](VisualState& s) {
           s.roi.enabled = true;
           s.roi.halfSize = {20, 40, 15};
           s.roi.rotationDegrees = {0, 0, 30};
         }},
        {"roi-sphere-clipping-meshes",
         [](VisualState& s) {
           s.roi.enabled = true;
           s.roi.shape = RoiShape::Sphere;
           s.roi.halfSize = glm::dvec3(28);
           s.roi.clipMeshes = true;
         }},
        {"windowing",
         [](VisualState& s) {
           s.windowing = {250.0, 200.0};
         }},
        {"hue", [](VisualState& s) { s.colorAdjustment.hueDegrees = 120.0; }},
        {"saturation", [](VisualState& s) { s.colorAdjustment.saturation = 0.2; }},
        {"brightness", [](VisualState& s) { s.colorAdjustment.brightness = 0.3; }},
        {"contrast", [](VisualState& s) { s.colorAdjustment.contrast = 2.0; }},
        {"transfer-function-off",
         [](VisualState& s) {
           s.transferFunction.enabled = false;
           s.transferFunction.greyscaleOpacity = 0.2F;
         }},
        {"gradient-shading", [](VisualState& s) { s.gradientShading = true; }},
        {"segment-opacity", [](VisualState& s) { s.segments[1].opacity = 0.9F; }},
        {"segment-hidden", [](VisualState& s) { s.segments[2].visible = false; }},
        {"segment-colour",
         [](VisualState& s) {
           s.segments[0].color = {0.1F, 0.9F, 0.9F};
         }},
        {"background",
         [](VisualState& s) {
           s.background = {0.2F, 0.2F, 0.3F};
         }},
    };
    for (const Variant& variant : variants) {
      VisualState state = scene.visualState;
      variant.apply(state);
      const test::GlFrame frame = harness_->render(state, test::frontCamera(), kSize);
      QVERIFY2(frame.rgba != plain.rgba,
               qPrintable(QString("%1 did not change the image").arg(variant.name)));
      expectSameAsReference(std::string("tool-") + variant.name, state);
    }
  }
};

QTEST_MAIN(HybridRendererBehaviourGLTest)
#include "HybridRendererBehaviourGLTest.moc"
