// OccupiedBrickBox, which lets the march jump over the empty space before and after the bricks
// that can contribute: on random flags and odd volume sizes (partial last bricks), every sample
// position outside the box must fall in a brick that does not contribute, by the brick rule of
// BrickValueRange (floor of the clamped position over the brick size); and the box must be
// tight: each side is a brick face or open, with a contributing brick in the layer inside it.
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <random>

#include "reference/OccupiedBrickBox.h"

using namespace diaphane;
using reference::OccupiedBrickBox;

namespace {

struct Grid {
  glm::ivec3 dimensions;
  int brickSize;
  [[nodiscard]] glm::ivec3 bricks() const { return (dimensions + brickSize - 1) / brickSize; }
  [[nodiscard]] std::size_t count() const {
    const glm::ivec3 b = bricks();
    return static_cast<std::size_t>(b.x) * static_cast<std::size_t>(b.y) *
           static_cast<std::size_t>(b.z);
  }
  [[nodiscard]] std::size_t index(glm::ivec3 brick) const {
    const glm::ivec3 b = bricks();
    return static_cast<std::size_t>(brick.x + b.x * (brick.y + b.y * brick.z));
  }
  // The brick a sample at this index-space position reads, as BrickValueRange places it.
  [[nodiscard]] glm::ivec3 brickOf(glm::dvec3 position) const {
    const glm::dvec3 clamped = glm::clamp(position, glm::dvec3(0.0), glm::dvec3(dimensions - 1));
    return glm::ivec3(glm::floor(clamped)) / brickSize;
  }
};

// Random flags inside the bricks [low, high], none outside.
std::vector<std::uint8_t> randomFlags(const Grid& grid, std::mt19937& random, glm::ivec3 low,
                                      glm::ivec3 high) {
  std::vector<std::uint8_t> flags(grid.count(), 0);
  std::bernoulli_distribution on(0.3);
  for (int k = low.z; k <= high.z; ++k)
    for (int j = low.y; j <= high.y; ++j)
      for (int i = low.x; i <= high.x; ++i) flags[grid.index({i, j, k})] = on(random) ? 1 : 0;
  return flags;
}

bool layerContributes(const Grid& grid, const std::vector<std::uint8_t>& flags, int axis,
                      int layer) {
  const glm::ivec3 bricks = grid.bricks();
  for (int k = 0; k < bricks.z; ++k)
    for (int j = 0; j < bricks.y; ++j)
      for (int i = 0; i < bricks.x; ++i) {
        const glm::ivec3 brick(i, j, k);
        if (brick[axis] == layer && flags[grid.index(brick)] != 0) return true;
      }
  return false;
}

bool outside(const OccupiedBrickBox& box, glm::dvec3 p) {
  return box.empty() || glm::any(glm::lessThan(p, box.low())) ||
         glm::any(glm::greaterThanEqual(p, box.high()));
}

}  // namespace

class OccupiedBrickBoxTest : public QObject {
  Q_OBJECT

 private slots:
  void noContributingBrickIsAnEmptyBox() {
    const Grid grid{{20, 17, 9}, 8};
    const std::vector<std::uint8_t> none(grid.count(), 0);
    QVERIFY(OccupiedBrickBox::of(none, grid.bricks(), grid.brickSize, grid.dimensions).empty());
  }

  void everyBrickIsOpenOnEverySide() {
    const Grid grid{{20, 17, 9}, 8};
    const std::vector<std::uint8_t> all(grid.count(), 1);
    const OccupiedBrickBox box =
        OccupiedBrickBox::of(all, grid.bricks(), grid.brickSize, grid.dimensions);
    QVERIFY(!box.empty());
    for (int axis = 0; axis < 3; ++axis) {
      QVERIFY(box.low()[axis] < -0.5);
      QVERIFY(box.high()[axis] > grid.dimensions[axis] - 0.5);
    }
  }

  void oneInnerBrickIsClosedOnEverySide() {
    const Grid grid{{40, 40, 40}, 8};
    std::vector<std::uint8_t> flags(grid.count(), 0);
    flags[grid.index({2, 1, 3})] = 1;
    const OccupiedBrickBox box =
        OccupiedBrickBox::of(flags, grid.bricks(), grid.brickSize, grid.dimensions);
    QCOMPARE(box.low(), glm::dvec3(16.0, 8.0, 24.0));
    QCOMPARE(box.high(), glm::dvec3(24.0, 16.0, 32.0));
  }

  void samplesOutsideLieInEmptyBricks_data() {
    QTest::addColumn<int>("seed");
    for (int seed = 1; seed <= 24; ++seed) QTest::newRow(qPrintable(QString::number(seed))) << seed;
  }
  void samplesOutsideLieInEmptyBricks() {
    QFETCH(int, seed);
    std::mt19937 random(static_cast<unsigned>(seed));
    std::uniform_int_distribution<int> extent(1, 40);
    const Grid grid{{extent(random), extent(random), extent(random)}, seed % 3 == 0 ? 4 : 8};
    const glm::ivec3 bricks = grid.bricks();
    // A random block of bricks holds the contributing ones, so that boxes open and closed on
    // each side occur.
    glm::ivec3 low;
    glm::ivec3 high;
    for (int axis = 0; axis < 3; ++axis) {
      std::uniform_int_distribution<int> pick(0, bricks[axis] - 1);
      const int a = pick(random);
      const int b = pick(random);
      low[axis] = std::min(a, b);
      high[axis] = std::max(a, b);
    }
    const std::vector<std::uint8_t> flags = randomFlags(grid, random, low, high);
    const OccupiedBrickBox box =
        OccupiedBrickBox::of(flags, bricks, grid.brickSize, grid.dimensions);
    // Positions over the volume's box and beyond it, half a voxel apart (brick faces are at whole
    // voxels).
    const glm::dvec3 to = glm::dvec3(grid.dimensions) + 2.0;
    for (double z = -3.0; z <= to.z; z += 0.5) {
      for (double y = -3.0; y <= to.y; y += 0.5) {
        for (double x = -3.0; x <= to.x; x += 0.5) {
          const glm::dvec3 p(x, y, z);
          if (!outside(box, p)) continue;
          const glm::ivec3 brick = grid.brickOf(p);
          QVERIFY2(flags[grid.index(brick)] == 0,
                   qPrintable(QString("a sample at (%1, %2, %3) outside the box lies in "
                                      "contributing brick (%4, %5, %6)")
                                  .arg(x)
                                  .arg(y)
                                  .arg(z)
                                  .arg(brick.x)
                                  .arg(brick.y)
                                  .arg(brick.z)));
        }
      }
    }
    if (box.empty()) {
      QCOMPARE(std::count(flags.begin(), flags.end(), std::uint8_t{1}), 0);
      return;
    }
    for (int axis = 0; axis < 3; ++axis) {
      const bool openLow = box.low()[axis] < -0.5;
      const bool openHigh = box.high()[axis] > grid.dimensions[axis] - 0.5;
      if (!openLow) QCOMPARE(std::fmod(box.low()[axis], grid.brickSize), 0.0);
      if (!openHigh) QCOMPARE(std::fmod(box.high()[axis], grid.brickSize), 0.0);
      const int lowLayer = openLow ? 0 : static_cast<int>(box.low()[axis]) / grid.brickSize;
      const int highLayer =
          openHigh ? bricks[axis] - 1 : static_cast<int>(box.high()[axis]) / grid.brickSize - 1;
      QVERIFY2(layerContributes(grid, flags, axis, lowLayer), "the low side is not tight");
      QVERIFY2(layerContributes(grid, flags, axis, highLayer), "the high side is not tight");
    }
  }
};

QTEST_APPLESS_MAIN(OccupiedBrickBoxTest)
#include "OccupiedBrickBoxTest.moc"
