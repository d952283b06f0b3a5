// ValueHistogram: exact counts per bin on tiny synthetic volumes, the smallest and largest
// values in the first and last bins, a single-valued volume, and the log-scaled height.
#include <QtTest>
#include <cmath>
#include <stdexcept>

#include "model/ValueHistogram.h"
#include "model/Volume.h"

using namespace diaphane;

namespace {

Volume volumeOf(std::vector<std::int16_t> values) {
  const int count = static_cast<int>(values.size());
  return Volume({count, 1, 1}, glm::dmat4(1.0), std::move(values));
}

}  // namespace

class ValueHistogramTest : public QObject {
  Q_OBJECT
 private slots:
  void countsEachBinExactly() {
    // Range -1000..1000 in 4 bins of 500: [-1000,-500) [-500,0) [0,500) [500,1000].
    const Volume volume = volumeOf({-1000, -999, -501, -500, 0, 0, 499, 500, 999, 1000});
    const ValueHistogram histogram(volume, 4);
    QCOMPARE(histogram.binCount(), 4);
    QCOMPARE(histogram.minimumValue(), -1000);
    QCOMPARE(histogram.maximumValue(), 1000);
    QCOMPARE(histogram.count(0), std::uint64_t{3});
    QCOMPARE(histogram.count(1), std::uint64_t{1});
    QCOMPARE(histogram.count(2), std::uint64_t{3});
    QCOMPARE(histogram.count(3), std::uint64_t{3});
    QCOMPARE(histogram.largestCount(), std::uint64_t{3});
    QCOMPARE(histogram.binLowerEdge(1), -500.0);
    QCOMPARE(histogram.binLowerEdge(4), 1000.0);
  }

  void edgeValuesLandInTheFirstAndLastBins() {
    // More bins than distinct values: the extremes must still reach both ends.
    const Volume volume = volumeOf({-3, -3, 2, 7, 7, 7});
    const ValueHistogram histogram(volume, 256);
    QCOMPARE(histogram.count(0), std::uint64_t{2});
    QCOMPARE(histogram.count(255), std::uint64_t{3});
    QCOMPARE(histogram.binOf(2), 128);  // 5 of 10 across the range
    QCOMPARE(histogram.count(128), std::uint64_t{1});
    QCOMPARE(histogram.binOf(-30000), 0);
    QCOMPARE(histogram.binOf(30000), 255);
    std::uint64_t total = 0;
    for (const std::uint64_t count : histogram.counts()) total += count;
    QCOMPARE(total, std::uint64_t{6});
  }

  void fullInt16RangeFitsWithoutOverflow() {
    const Volume volume = volumeOf({-32768, 0, 32767});
    const ValueHistogram histogram(volume, 2);
    QCOMPARE(histogram.count(0), std::uint64_t{1});
    QCOMPARE(histogram.count(1), std::uint64_t{2});  // 0 is past the midpoint -0.5
  }

  void singleValueGoesToTheFirstBin() {
    const ValueHistogram histogram(volumeOf({42, 42, 42}), 8);
    QCOMPARE(histogram.count(0), std::uint64_t{3});
    QCOMPARE(histogram.count(7), std::uint64_t{0});
  }

  void logHeightIsZeroToOne() {
    const ValueHistogram histogram(volumeOf({0, 1, 1, 1, 1, 1, 1, 1, 10}), 2);
    // Bin 0: 8 values (0 and the seven 1s), bin 1: the 10.
    QCOMPARE(histogram.count(0), std::uint64_t{8});
    QCOMPARE(histogram.logHeight(0), 1.0);
    QCOMPARE(histogram.logHeight(1), std::log(2.0) / std::log(9.0));
    const ValueHistogram sparse(volumeOf({0, 10}), 3);
    QCOMPARE(sparse.logHeight(1), 0.0);
  }

  void emptyInputsAreHandled() {
    const ValueHistogram none;
    QVERIFY(none.empty());
    QCOMPARE(none.logHeight(0), 0.0);
    const ValueHistogram emptyVolume(Volume{}, 4);
    QCOMPARE(emptyVolume.binCount(), 4);
    QCOMPARE(emptyVolume.largestCount(), std::uint64_t{0});
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)ValueHistogram(volumeOf({1}), 0));
  }
};

QTEST_GUILESS_MAIN(ValueHistogramTest)
#include "ValueHistogramTest.moc"
