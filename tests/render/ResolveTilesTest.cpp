// ResolveTiles: the scattered tiles of a frame cover every workgroup exactly once, for frame
// sizes that are and are not whole tiles, and neighbours in the order lie apart.
#include <QtTest>
#include <vector>

#include "render/ResolveTiles.h"

using diaphane::render::ResolveTiles;

class ResolveTilesTest : public QObject {
  Q_OBJECT
 private slots:
  void everyWorkgroupOnce_data() {
    QTest::addColumn<int>("width");
    QTest::addColumn<int>("height");
    QTest::newRow("1 x 1") << 1 << 1;
    QTest::newRow("whole tiles") << 256 << 64;
    QTest::newRow("ragged") << 500 << 859;
    QTest::newRow("a column") << 7 << 1000;
    QTest::newRow("a row") << 1921 << 3;
  }
  void everyWorkgroupOnce() {
    QFETCH(int, width);
    QFETCH(int, height);
    const ResolveTiles tiles({width, height});
    const glm::uvec2 grid = tiles.whole().workgroups;
    QCOMPARE(grid, glm::uvec2((width + 7) / 8, (height + 7) / 8));
    std::vector<int> covered(static_cast<std::size_t>(grid.x) * grid.y, 0);
    for (std::uint64_t i = 0; i < tiles.count(); ++i) {
      const ResolveTiles::Tile tile = tiles.tile(i);
      QVERIFY(tile.workgroups.x > 0 && tile.workgroups.y > 0);
      const glm::uvec2 first = glm::uvec2(tile.origin) / ResolveTiles::kWorkgroupSize;
      for (GLuint y = first.y; y < first.y + tile.workgroups.y; ++y) {
        for (GLuint x = first.x; x < first.x + tile.workgroups.x; ++x) {
          QVERIFY(x < grid.x && y < grid.y);
          ++covered[static_cast<std::size_t>(y) * grid.x + x];
        }
      }
    }
    for (const int times : covered) QCOMPARE(times, 1);
  }

  // Consecutive tiles are far apart, so that the dense middle of a volume is spread over the
  // pieces rather than met all at once.
  void consecutiveTilesLieApart() {
    const ResolveTiles tiles({1000, 860});
    int nearNeighbours = 0;
    for (std::uint64_t i = 1; i < tiles.count(); ++i) {
      const glm::ivec2 step = tiles.tile(i).origin - tiles.tile(i - 1).origin;
      if (std::abs(step.y) < 64) ++nearNeighbours;
    }
    QVERIFY2(nearNeighbours < static_cast<int>(tiles.count() / 4),
             qPrintable(QString("%1 of %2").arg(nearNeighbours).arg(tiles.count())));
  }
};

QTEST_GUILESS_MAIN(ResolveTilesTest)
#include "ResolveTilesTest.moc"
