// FrameBudget: full quality while frames fit; a frame over budget drops one level at once, down
// to the cheapest and no further; quality climbs back one level only after a run of comfortable
// frames, and a frame that is merely within budget neither drops nor climbs.
#include <QtTest>

#include "model/FrameBudget.h"

using namespace diaphane;

class FrameBudgetTest : public QObject {
  Q_OBJECT
 private slots:
  void framesWithinBudgetKeepFullQuality() {
    FrameBudget budget(10.0);
    for (int i = 0; i < 100; ++i) budget.record(9.0);
    QCOMPARE(budget.level(), std::size_t{0});
    QCOMPARE(budget.quality().stepFactor, 1.0);
    QCOMPARE(budget.quality().resolutionScale, 1.0);
  }

  void eachFrameOverBudgetLowersTheCostDownToTheCheapest() {
    FrameBudget budget(10.0);
    double lastCost = 1.0;
    for (std::size_t i = 1; i < FrameBudget::kLevels; ++i) {
      budget.record(25.0);
      QCOMPARE(budget.level(), i);
      const FrameBudget::Quality q = budget.quality();
      // Relative cost: pixels over step; each level is cheaper than the one before.
      const double cost = q.resolutionScale * q.resolutionScale / q.stepFactor;
      QVERIFY(cost < lastCost);
      lastCost = cost;
    }
    budget.record(1000.0);
    QCOMPARE(budget.level(), FrameBudget::kLevels - 1);
  }

  void qualityClimbsBackOnlyAfterARunOfComfortableFrames() {
    FrameBudget budget(10.0);
    budget.record(20.0);
    budget.record(20.0);
    QCOMPARE(budget.level(), std::size_t{2});
    for (int i = 0; i < FrameBudget::kFramesToClimb - 1; ++i) budget.record(2.0);
    QCOMPARE(budget.level(), std::size_t{2});
    budget.record(2.0);
    QCOMPARE(budget.level(), std::size_t{1});
    // A frame within budget but not comfortable restarts the run.
    for (int i = 0; i < FrameBudget::kFramesToClimb - 1; ++i) budget.record(2.0);
    budget.record(8.0);
    for (int i = 0; i < FrameBudget::kFramesToClimb - 1; ++i) budget.record(2.0);
    QCOMPARE(budget.level(), std::size_t{1});
    budget.record(2.0);
    QCOMPARE(budget.level(), std::size_t{0});
  }
};

QTEST_APPLESS_MAIN(FrameBudgetTest)
#include "FrameBudgetTest.moc"
