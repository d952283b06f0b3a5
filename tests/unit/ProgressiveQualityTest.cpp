// ProgressiveQuality: nothing is predicted before it is measured (the cheapest quality then);
// the resolve scales with pixels and step, the mesh pass between the sizes measured; the
// interactive quality is the best predicted within the budget's target, sticking to the size of
// the kept lists when the camera did not move; refinement climbs by about four times the cost
// to full quality.
#include <QtTest>

#include "model/ProgressiveQuality.h"

using diaphane::FrameQuality;
using diaphane::ProgressiveQuality;

namespace {

constexpr std::uint64_t kView = 1000 * 800;

const FrameQuality kFull{1.0, 1.0};
const FrameQuality kHalf{0.5, 1.0};
const FrameQuality kQuarter{0.25, 1.0};

}  // namespace

class ProgressiveQualityTest : public QObject {
  Q_OBJECT
 private slots:
  void theLadderRunsFromFullToTheCheapest() {
    const auto& ladder = ProgressiveQuality::ladder();
    QVERIFY(ladder.front() == kFull);
    QVERIFY(ladder.front().full());
    QVERIFY(!ladder.back().full());
    for (std::size_t i = 1; i < ladder.size(); ++i) {
      QVERIFY(ladder[i].resolutionScale <= ladder[i - 1].resolutionScale);
    }
  }

  void nothingIsPredictedBeforeItIsMeasured() {
    const ProgressiveQuality quality;
    QVERIFY(!quality.predictMs(kFull, kView, false).has_value());
    QVERIFY(quality.interactive(kView, true) == ProgressiveQuality::ladder().back());
    QVERIFY(quality.refinement(ProgressiveQuality::ladder().back(), kView) == kFull);
  }

  void predictionsScaleWithPixelsAndStep() {
    ProgressiveQuality quality;
    // 1 µs a pixel at step factor 1; the mesh pass 40 ms at a quarter's size.
    const std::uint64_t quarterPixels = ProgressiveQuality::pixelsAt(kQuarter, kView);
    quality.record(kQuarter, quarterPixels, 40.0, 1e-3 * static_cast<double>(quarterPixels));
    QCOMPARE(*quality.predictMs(kFull, kView, false), 800.0);
    QCOMPARE(*quality.predictMs({1.0, 2.0}, kView, false), 400.0);  // another step, scaled
    QCOMPARE(*quality.predictMs(kQuarter, kView, true), 40.0 + 50.0);
    // One size of mesh pass measured: the square root of the pixel ratio elsewhere.
    QCOMPARE(*quality.predictMs(kFull, kView, true), 800.0 + 40.0 * 4.0);
    // A second size: a straight line between them.
    const std::uint64_t halfPixels = ProgressiveQuality::pixelsAt(kHalf, kView);
    quality.record(kHalf, halfPixels, 60.0, 1e-3 * static_cast<double>(halfPixels));
    const double between = *quality.predictMs({1.0 / 3.0, 1.0}, kView, true) -
                           *quality.predictMs({1.0 / 3.0, 1.0}, kView, false);
    QVERIFY2(between > 40.0 && between < 60.0, qPrintable(QString::number(between)));
  }

  void theOverheadBetweenFramesCounts() {
    ProgressiveQuality quality;
    quality.record(kFull, kView, std::nullopt, 50.0);
    const double before = *quality.predictMs(kFull, kView, false);
    quality.recordOverhead(80.0, 50.0);
    QCOMPARE(*quality.predictMs(kFull, kView, false), before + 15.0);  // half of 30, the newest
    quality.recordOverhead(40.0, 50.0);  // shorter than its work: not a measurement
    QCOMPARE(*quality.predictMs(kFull, kView, false), before + 15.0);
  }

  void interactiveFramesKeepToTheBudget() {
    ProgressiveQuality quality(100.0);
    quality.record(kFull, kView, 100.0, 800.0);  // 1 µs a pixel, 100 ms of mesh pass at full
    const FrameQuality chosen = quality.interactive(kView, false, 0);
    const double predicted = *quality.predictMs(chosen, kView, true);
    QVERIFY2(predicted <= ProgressiveQuality::kTargetShare * 100.0,
             qPrintable(QString::number(predicted)));
    // The next better quality would not have fitted.
    const auto& ladder = ProgressiveQuality::ladder();
    const auto at = std::find(ladder.begin(), ladder.end(), chosen);
    QVERIFY(at != ladder.end());
    if (at != ladder.begin()) {
      QVERIFY(*quality.predictMs(*(at - 1), kView, true) >
              ProgressiveQuality::kTargetShare * 100.0);
    }
    // A generous budget: full quality at once.
    quality.setBudget(10000.0);
    QVERIFY(quality.interactive(kView, true) == kFull);
  }

  // With the camera still (a window drag), a size other than the kept lists' costs their mesh
  // pass again: the quality stays at the lists' size unless a better one fits with it.
  void aStillCameraSticksToTheListsSize() {
    ProgressiveQuality quality(100.0);
    quality.record(kFull, kView, 400.0, 1000.0);
    // A quarter's resolve alone would fit (62.5 ms), not with its mesh pass (100 ms more); the
    // lists were built at an eighth.
    const FrameQuality eighth{0.125, 1.0};
    const std::uint64_t listPixels = ProgressiveQuality::pixelsAt(eighth, kView);
    QVERIFY(quality.interactive(kView, false, listPixels) == eighth);
    // Without kept lists at any size the quarter would have been chosen.
    QVERIFY(quality.interactive(kView, false, ProgressiveQuality::pixelsAt(kQuarter, kView)) ==
            kQuarter);
  }

  // During an interaction the quality stays unless a better one fits with room to spare, or
  // the current one no longer fits.
  void theQualityOfAnInteractionHoldsSteady() {
    ProgressiveQuality quality(100.0);
    // 1.575 µs a pixel: a third of the size at twice the step costs 70 ms, within the target
    // (75) but not within the room a switch needs (60); a quarter at twice the step costs 39.
    quality.record(kFull, kView, 0.0, 1.575e-3 * static_cast<double>(kView));
    const FrameQuality third{1.0 / 3.0, 2.0};
    const FrameQuality quarter{0.25, 2.0};
    const std::uint64_t lists = ProgressiveQuality::pixelsAt(third, kView);
    QVERIFY(quality.interactive(kView, false, lists) == third);
    QVERIFY(quality.interactive(kView, false, lists, quarter) == quarter);
    // A current quality that no longer fits gives way to the best that does.
    QVERIFY(quality.interactive(kView, false, lists, FrameQuality{1.0 / 3.0, 1.0}) == third);
  }

  void refinementClimbsToFullQuality() {
    ProgressiveQuality quality;
    quality.record(kFull, kView, 100.0, 800.0);
    FrameQuality shown = ProgressiveQuality::ladder().back();
    int steps = 0;
    double cost = *quality.predictMs(shown, kView, true);
    while (!shown.full()) {
      const FrameQuality next = quality.refinement(shown, kView);
      QVERIFY(next.resolutionScale >= shown.resolutionScale);
      const double nextCost = *quality.predictMs(next, kView, true);
      QVERIFY(next.full() || nextCost >= ProgressiveQuality::kRefinementRatio * cost);
      shown = next;
      cost = nextCost;
      QVERIFY(++steps < 10);
    }
    QVERIFY(steps >= 2);  // through at least one intermediate frame
  }
};

QTEST_GUILESS_MAIN(ProgressiveQualityTest)
#include "ProgressiveQualityTest.moc"
