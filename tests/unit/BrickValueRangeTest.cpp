// BrickValueRange and ClassificationLut::transparentBetween, the CPU half of empty-space
// skipping: each brick's range against a brute-force scan of the voxels its samples can read
// (the brick plus a voxel of margin on each side), odd sizes that leave partial bricks, and the
// table's transparency test against interpolating it at many HU.
#include <QtTest>
#include <algorithm>
#include <random>

#include "model/VisualState.h"
#include "model/Volume.h"
#include "reference/BrickValueRange.h"
#include "reference/ClassificationLut.h"

using namespace diaphane;
using reference::BrickValueRange;
using reference::ClassificationLut;

namespace {

Volume randomVolume(glm::ivec3 dims, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> value(-32768, 32767);
  std::vector<std::int16_t> voxels(static_cast<std::size_t>(dims.x * dims.y * dims.z));
  for (auto& voxel : voxels) voxel = static_cast<std::int16_t>(value(random));
  return Volume(dims, glm::dmat4(1.0), std::move(voxels));
}

// A table that is opaque only for HU in [low, high] (a box transfer function).
VisualState boxTransferFunction(double low, double high) {
  VisualState state;
  state.windowing = {0.0, 2000.0};
  state.transferFunction.enabled = true;
  state.transferFunction.points = {{low - 0.25, {1.0F, 1.0F, 1.0F, 0.0F}},
                                   {low, {1.0F, 1.0F, 1.0F, 0.5F}},
                                   {high, {1.0F, 1.0F, 1.0F, 0.5F}},
                                   {high + 0.25, {1.0F, 1.0F, 1.0F, 0.0F}}};
  return state;
}

}  // namespace

class BrickValueRangeTest : public QObject {
  Q_OBJECT
 private slots:
  void rangesCoverEveryVoxelASampleCanRead_data() {
    QTest::addColumn<int>("brickSize");
    QTest::addColumn<int>("nx");
    QTest::addColumn<int>("ny");
    QTest::addColumn<int>("nz");
    QTest::newRow("8, partial bricks") << 8 << 21 << 17 << 9;
    QTest::newRow("4, one slice") << 4 << 13 << 6 << 1;
    QTest::newRow("1") << 1 << 5 << 4 << 3;
    QTest::newRow("bigger than the volume") << 16 << 7 << 5 << 3;
  }
  void rangesCoverEveryVoxelASampleCanRead() {
    QFETCH(int, brickSize);
    QFETCH(int, nx);
    QFETCH(int, ny);
    QFETCH(int, nz);
    const glm::ivec3 dims{nx, ny, nz};
    const Volume volume = randomVolume(dims, 7U);
    const BrickValueRange ranges(volume, brickSize);
    const glm::ivec3 bricks = (dims + brickSize - 1) / brickSize;
    QCOMPARE(ranges.bricks(), bricks);
    QCOMPARE(ranges.brickCount(), static_cast<std::size_t>(bricks.x * bricks.y * bricks.z));
    std::size_t index = 0;
    for (int bz = 0; bz < bricks.z; ++bz) {
      for (int by = 0; by < bricks.y; ++by) {
        for (int bx = 0; bx < bricks.x; ++bx, ++index) {
          const glm::ivec3 brick{bx, by, bz};
          const glm::ivec3 first = glm::max(brick * brickSize - 1, glm::ivec3(0));
          const glm::ivec3 last = glm::min((brick + 1) * brickSize + 1, dims - 1);
          int low = 32767;
          int high = -32768;
          for (int k = first.z; k <= last.z; ++k) {
            for (int j = first.y; j <= last.y; ++j) {
              for (int i = first.x; i <= last.x; ++i) {
                low = std::min(low, int{volume.at(i, j, k)});
                high = std::max(high, int{volume.at(i, j, k)});
              }
            }
          }
          QCOMPARE(int{ranges.minimum()[index]}, low);
          QCOMPARE(int{ranges.maximum()[index]}, high);
        }
      }
    }
  }

  void aBrickSeesItsNeighboursEdgeVoxels() {
    // One bright voxel, the first of brick 1 along x. Brick 0 reads voxels 0..9, brick 1 7..17
    // and brick 2 15..23: the first two see it, the third does not.
    std::vector<std::int16_t> voxels(24 * 2 * 2, -1000);
    Volume volume({24, 2, 2}, glm::dmat4(1.0), voxels);
    volume.voxels()[8] = 500;  // voxel (8, 0, 0): the first of brick 1
    const BrickValueRange ranges(volume, 8);
    QCOMPARE(int{ranges.maximum()[0]}, 500);
    QCOMPARE(int{ranges.maximum()[1]}, 500);
    QCOMPARE(int{ranges.maximum()[2]}, -1000);
    QCOMPARE(int{ranges.minimum()[1]}, -1000);
  }

  void transparentBetweenAgreesWithTheTable() {
    const ClassificationLut table(boxTransferFunction(100.0, 200.0),
                                  reference::LutPurpose::Compositing);
    QVERIFY(table.transparentBetween(-1000.0, 50.0));
    QVERIFY(table.transparentBetween(250.0, 900.0));
    QVERIFY(!table.transparentBetween(-1000.0, 150.0));
    QVERIFY(!table.transparentBetween(150.0, 150.0));
    QVERIFY(!table.transparentBetween(-5000.0, 5000.0));
    QVERIFY(table.transparentBetween(-32768.0, -1001.0));  // below the window: outside the table
    QVERIFY(table.transparentBetween(1001.0, 32767.0));    // above it
    QVERIFY(!table.transparentEverywhere());
    // Wherever it says transparent, interpolating the table gives alpha 0 exactly.
    std::mt19937 random(3U);
    std::uniform_real_distribution<double> hu(-1200.0, 1200.0);
    std::uniform_real_distribution<double> width(0.0, 300.0);
    int transparentRanges = 0;
    for (int trial = 0; trial < 2000; ++trial) {
      const double low = hu(random);
      const double high = low + width(random);
      if (!table.transparentBetween(low, high)) continue;
      ++transparentRanges;
      for (int s = 0; s <= 64; ++s) {
        const double at = low + (high - low) * s / 64.0;
        QVERIFY2(table.sample(at).a == 0.0,
                 qPrintable(QString("HU %1 in [%2, %3]").arg(at).arg(low).arg(high)));
      }
    }
    QVERIFY(transparentRanges > 200);
  }

  void maximumIntensityIsNeverTransparent() {
    const ClassificationLut table(boxTransferFunction(100.0, 200.0),
                                  reference::LutPurpose::MaximumIntensity);
    QVERIFY(!table.transparentBetween(-1000.0, 50.0));
    QVERIFY(!table.transparentEverywhere());
  }

  void everyBrickOfAnAirVolumeIsEmptyUnderABoneTable() {
    Volume air({20, 20, 20}, glm::dmat4(1.0), std::vector<std::int16_t>(8000, -1000));
    air.voxels()[static_cast<std::size_t>(10 + 20 * (10 + 20 * 10))] = 150;  // one voxel in the box
    const BrickValueRange ranges(air, 8);
    const ClassificationLut table(boxTransferFunction(100.0, 200.0),
                                  reference::LutPurpose::Compositing);
    const std::vector<std::uint8_t> flags = ranges.contributing(table);
    // Brick 0 reads voxels 0..9 on each axis, brick 1 7..17, brick 2 15..19: only brick 1 sees 10.
    QCOMPARE(std::count(flags.begin(), flags.end(), std::uint8_t{1}), std::ptrdiff_t{1});
    QCOMPARE(int{flags[1 + 3 * (1 + 3 * 1)]}, 1);
  }
};

QTEST_MAIN(BrickValueRangeTest)
#include "BrickValueRangeTest.moc"
