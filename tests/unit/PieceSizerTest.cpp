// PieceSizer: the first piece is the given size; later pieces fit the slice at the highest
// cost per unit seen lately; no limit takes all that is left; never less than one unit.
#include <QtTest>
#include <limits>

#include "model/PieceSizer.h"

using diaphane::PieceSizer;

class PieceSizerTest : public QObject {
  Q_OBJECT
 private slots:
  void theFirstPieceIsTheGivenSize() {
    const PieceSizer sizer(64);
    QCOMPARE(sizer.units(10.0, 1000), std::uint64_t{64});
    QCOMPARE(sizer.units(10.0, 20), std::uint64_t{20});  // never more than is left
    QVERIFY(!sizer.msPerUnit().has_value());
  }

  void withoutALimitAPieceIsAllThatIsLeft() {
    PieceSizer sizer(64);
    sizer.record(10, 100.0);
    QCOMPARE(sizer.units(std::numeric_limits<double>::infinity(), 12345), std::uint64_t{12345});
    QCOMPARE(sizer.units(1.0, 0), std::uint64_t{0});
  }

  void piecesFitTheSliceAtTheMeasuredCost() {
    PieceSizer sizer(64);
    sizer.record(100, 50.0);  // 0.5 ms a unit
    QCOMPARE(sizer.units(10.0, 1000), std::uint64_t{20});
    QCOMPARE(sizer.units(0.1, 1000), std::uint64_t{1});  // at least one unit
    QCOMPARE(sizer.units(-5.0, 1000), std::uint64_t{1});
  }

  // A dearer piece raises the estimate at once, a cheaper one lowers it by a tenth, so that one
  // cheap piece does not make the next overrun.
  void theEstimateFollowsTheDearestLately() {
    PieceSizer sizer(64);
    sizer.record(100, 10.0);   // 0.1 ms a unit
    sizer.record(100, 100.0);  // 1 ms a unit
    QCOMPARE(*sizer.msPerUnit(), 1.0);
    sizer.record(100, 10.0);
    QVERIFY(std::abs(*sizer.msPerUnit() - 0.9) < 1e-12);
    for (int i = 0; i < 100; ++i) sizer.record(100, 10.0);
    QVERIFY(std::abs(*sizer.msPerUnit() - 0.1) < 1e-9);
  }

  void measurementsOfNothingTeachNothing() {
    PieceSizer sizer(64);
    sizer.record(0, 5.0);
    sizer.record(10, 0.0);
    sizer.record(10, std::numeric_limits<double>::quiet_NaN());
    sizer.record(10, std::numeric_limits<double>::infinity());
    QVERIFY(!sizer.msPerUnit().has_value());
    QCOMPARE(sizer.units(10.0, 1000), std::uint64_t{64});
  }
};

QTEST_GUILESS_MAIN(PieceSizerTest)
#include "PieceSizerTest.moc"
