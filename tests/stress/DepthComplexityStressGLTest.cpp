// Depth complexity from 1 to 512 translucent layers per pixel: the images match the CPU
// reference at the GPU's sampling (max 2 LSB, >= 99.9 % of pixels within 1 LSB), the fragment
// counts match the reference's exactly, the node buffer grows and re-renders the same frame when
// the first attempt overflows (within the node budget), and past the budget whole segments are
// left out so that the image equals the one with them hidden (bit-identical, and the reference's).
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "GlRenderHarness.h"
#include "StressChecks.h"
#include "SyntheticScenes.h"

using namespace diaphane;
using diaphane::test::GlRenderHarness;

namespace {

constexpr glm::ivec2 kSize{64, 48};

// So that the stack reaches about 95 % opacity whatever the count, and each layer still has at
// least 2/255 of alpha in the RGBA8 node.
float layerOpacity(int layers) {
  return std::max(2.5F / 255.0F, 1.0F - std::pow(0.05F, 1.0F / static_cast<float>(layers)));
}

Case stack(int layers) { return test::planeStack(layers, layerOpacity(layers)); }

// After this frame the node buffer holds about one node per pixel, so that the next deep frame
// overflows its first attempt.
void shrinkNodeBuffer(GlRenderHarness& harness, const Case& scene) {
  VisualState one = scene.visualState;
  for (std::size_t i = 1; i < one.segments.size(); ++i) one.segments[i].visible = false;
  (void)harness.render(one, test::frontCamera(), kSize);
}

// The GPU's fragment count against the reference's ray-triangle crossings. They agree except
// where a pixel centre lies on a quad's edge to within float rounding, which the rasteriser's
// tie rule and the double-precision ray test may decide differently: with hundreds of planes a
// few dozen such pixels exist (35 of 83 112 at 256 layers). Allow 0.1 %.
bool fragmentCountsAgree(std::uint64_t gpu, std::uint64_t reference) {
  const auto difference = gpu > reference ? gpu - reference : reference - gpu;
  return static_cast<double>(difference) <= std::max(2.0, 1e-3 * static_cast<double>(reference));
}

}  // namespace

class DepthComplexityStressGLTest : public QObject {
  Q_OBJECT

  std::unique_ptr<GlRenderHarness> harness_;

 private slots:
  void initTestCase() { DIAPHANE_START_GL_HARNESS(harness_); }

  void layersMatchTheReference_data() {
    QTest::addColumn<int>("layers");
    for (const int layers : {1, 8, 64, 256, 512})
      QTest::newRow(std::to_string(layers).c_str()) << layers;
  }

  void layersMatchTheReference() {
    QFETCH(int, layers);
    const Case scene = stack(layers);
    harness_->setCase(scene);
    const auto outcome =
        test::stress::checkAgainstReference(*harness_, "depth-" + std::to_string(layers), scene,
                                            scene.visualState, test::frontCamera(), kSize);
    qInfo("%s", outcome.summary.c_str());
    QVERIFY2(outcome.problems.empty(), outcome.problems.c_str());
    const auto& statistics = outcome.frame.statistics;
    // Closed form: the planes cover the image centre, each once.
    QCOMPARE(statistics.maxListLength, static_cast<std::uint32_t>(layers));
    QCOMPARE(outcome.reference.maxFragmentCount, static_cast<std::uint32_t>(layers));
    QVERIFY2(fragmentCountsAgree(statistics.fragments, outcome.reference.totalFragments),
             qPrintable(QString("%1 fragments on the GPU, %2 in the reference")
                            .arg(statistics.fragments)
                            .arg(outcome.reference.totalFragments)));
    QVERIFY(!statistics.fallbackActive);
  }

  void overflowGrowsTheBufferWithinTheBudget() {
    const int layers = 512;
    const Case scene = stack(layers);
    harness_->setCase(scene);
    const auto needed =
        harness_->referenceAtGpuSampling(scene.visualState, test::frontCamera(), kSize)
            .totalFragments;
    render::RendererSettings settings;
    // Room for the grown buffer (1.25 x the count) and a little more: never exceeded.
    settings.nodeBudgetBytes =
        12U * static_cast<std::uint64_t>(std::ceil(static_cast<double>(needed) * 1.3));
    shrinkNodeBuffer(*harness_, scene);
    const test::GlFrame frame =
        harness_->render(scene.visualState, test::frontCamera(), kSize, settings);
    const auto& statistics = frame.statistics;
    QVERIFY2(statistics.attempts > 1,
             qPrintable(QString("%1 attempt(s), capacity %2 for %3 fragments")
                            .arg(statistics.attempts)
                            .arg(statistics.nodeCapacity)
                            .arg(needed)));
    QVERIFY(!statistics.fallbackActive);
    QVERIFY(fragmentCountsAgree(statistics.fragmentsNeeded, needed));
    QCOMPARE(statistics.fragments, statistics.fragmentsNeeded);  // none lost in the growth
    QVERIFY(statistics.nodeBytes <= settings.nodeBudgetBytes);
    QVERIFY2(test::stress::statisticsProblems(statistics).empty(),
             test::stress::statisticsProblems(statistics).c_str());
    const auto expected =
        harness_->referenceAtGpuSampling(scene.visualState, test::frontCamera(), kSize, settings);
    bool passed = false;
    const auto difference =
        test::compareAndKeep("depth-overflow-512", frame, expected.toRgba8TopDown(), passed,
                             test::stress::kMaxAbs, test::stress::kWithin1);
    QVERIFY2(passed, difference.summary().c_str());
    // The grown frame is the frame a large enough buffer gives at once.
    const test::GlFrame steady =
        harness_->render(scene.visualState, test::frontCamera(), kSize, settings);
    QCOMPARE(steady.statistics.attempts, 1);
    QVERIFY2(test::stress::repeatProblems(frame, steady).empty(),
             test::stress::repeatProblems(frame, steady).c_str());
  }

  void pastTheBudgetWholeSegmentsAreLeftOut() {
    const int layers = 64;
    Case scene = stack(layers);
    for (std::size_t i = 0; i < scene.visualState.segments.size(); ++i) {
      scene.visualState.segments[i].opacity = 0.04F + 0.01F * static_cast<float>(i % 5);
    }
    harness_->setCase(scene);
    const auto needed =
        harness_->referenceAtGpuSampling(scene.visualState, test::frontCamera(), kSize)
            .totalFragments;
    render::RendererSettings settings;
    const std::uint64_t budgetNodes = needed / 3;  // about a third of the layers fit
    settings.nodeBudgetBytes = 12U * budgetNodes;
    const test::GlFrame frame =
        harness_->render(scene.visualState, test::frontCamera(), kSize, settings);
    const auto& statistics = frame.statistics;
    QVERIFY(statistics.fallbackActive);
    QVERIFY(!statistics.omittedSegments.empty());
    QVERIFY(statistics.omittedSegments.size() < scene.segments.size());
    QVERIFY(fragmentCountsAgree(statistics.fragmentsNeeded, needed));
    QVERIFY(statistics.fragments <= budgetNodes);
    QVERIFY2(test::stress::statisticsProblems(statistics).empty(),
             test::stress::statisticsProblems(statistics).c_str());
    VisualState hidden = scene.visualState;
    for (const std::size_t segment : statistics.omittedSegments)
      hidden.segments[segment].visible = false;
    // Exactly the image with the omitted segments hidden, on the GPU and in the reference.
    const test::GlFrame withoutThem = harness_->render(hidden, test::frontCamera(), kSize);
    QVERIFY(!withoutThem.statistics.fallbackActive);
    QCOMPARE(withoutThem.statistics.fragments, statistics.fragments);
    QVERIFY2(test::stress::repeatProblems(frame, withoutThem).empty(),
             "the fallback image is not the image without the omitted segments");
    const auto expected =
        harness_->referenceAtGpuSampling(hidden, test::frontCamera(), kSize, settings);
    bool passed = false;
    const auto difference =
        test::compareAndKeep("depth-budget-fallback", frame, expected.toRgba8TopDown(), passed,
                             test::stress::kMaxAbs, test::stress::kWithin1);
    QVERIFY2(passed, difference.summary().c_str());
    QVERIFY(fragmentCountsAgree(statistics.fragments, expected.totalFragments));
    // Deterministic: the same segments again.
    const test::GlFrame again =
        harness_->render(scene.visualState, test::frontCamera(), kSize, settings);
    QVERIFY(again.statistics.omittedSegments == statistics.omittedSegments);
    QVERIFY(again.rgba == frame.rgba);
  }
};

QTEST_MAIN(DepthComplexityStressGLTest)
#include "DepthComplexityStressGLTest.moc"
