// The pre-integration table (core/reference/PreintegrationTable, twin of
// snippets/preintegration.glsl) against numerical integration of the same per-HU RGBA: a piece
// whose HU runs linearly from front to back, marched in 20 000 midpoint sub-steps through the
// full-resolution ClassificationLut, composited front to back. Stated tolerances:
// - grid nodes (no interpolation): 2e-4 on every channel (the table resolves the
//   classification at its own spacing and composes exactly);
// - any piece (bilinear between nodes, binary decomposition of the length): well within one
//   8-bit step) on a smooth transfer function, measured 8.8e-5 (5e-4 required);
// - a piece of constant HU is the midpoint rule exactly, and a piece equals its two halves
//   composited.
#include <QElapsedTimer>
#include <QtTest>
#include <cmath>
#include <random>

#include "LargestDifference.h"
#include "SyntheticScenes.h"
#include "reference/ClassificationLut.h"
#include "reference/Compositing.h"
#include "reference/PreintegrationTable.h"

using namespace diaphane;
using namespace diaphane::reference;

namespace {

// A soft-tissue-like function: a bump, a narrow peak and an opaque plateau.
VisualState peakedState() {
  return test::stateWithTransferFunction({100.0, 1200.0}, {{-300.0, {0.2F, 0.3F, 0.9F, 0.0F}},
                                                           {-100.0, {0.9F, 0.4F, 0.3F, 0.15F}},
                                                           {0.0, {0.9F, 0.8F, 0.3F, 0.0F}},
                                                           {200.0, {0.9F, 0.8F, 0.3F, 0.0F}},
                                                           {206.0, {1.0F, 1.0F, 1.0F, 0.9F}},
                                                           {212.0, {1.0F, 1.0F, 1.0F, 0.0F}},
                                                           {300.0, {1.0F, 0.9F, 0.8F, 0.0F}},
                                                           {500.0, {1.0F, 0.9F, 0.8F, 0.4F}},
                                                           {600.0, {1.0F, 1.0F, 1.0F, 1.0F}}});
}

// Smooth at the table's cell (4.7 HU): features hundreds of HU wide.
VisualState smoothState() {
  return test::stateWithTransferFunction({100.0, 1200.0}, {{-400.0, {0.2F, 0.3F, 0.9F, 0.0F}},
                                                           {-100.0, {0.9F, 0.4F, 0.3F, 0.3F}},
                                                           {150.0, {0.9F, 0.8F, 0.3F, 0.02F}},
                                                           {500.0, {1.0F, 0.9F, 0.8F, 0.6F}},
                                                           {650.0, {1.0F, 1.0F, 1.0F, 0.9F}}});
}

glm::dvec4 numericPiece(const ClassificationLut& lut, double frontHu, double backHu,
                        double lengthMm, int steps = 20000) {
  glm::dvec4 accumulated(0.0);
  const double step = lengthMm / steps;
  for (int s = 0; s < steps; ++s) {
    const double hu = frontHu + (backHu - frontHu) * (s + 0.5) / steps;
    Compositing::over(accumulated,
                      Compositing::correctOpacity(lut.sample(hu), step, lut.unitDistanceMm()));
  }
  return accumulated;
}

}  // namespace

class PreintegrationTableTest : public QObject {
  Q_OBJECT

  std::mt19937 random_{20260417U};
  double uniform(double low, double high) {
    return std::uniform_real_distribution<double>(low, high)(random_);
  }

 private slots:
  void nodesAreTheIntegral() {
    const ClassificationLut lut(peakedState(), LutPurpose::Compositing);
    const PreintegrationTable table(lut, 1.5);
    double worst = 0.0;
    for (int trial = 0; trial < 300; ++trial) {
      const int front = static_cast<int>(uniform(0, table.nodes()));
      const int back = static_cast<int>(uniform(0, table.nodes()));
      const int layer = trial % PreintegrationTable::kLengths;
      const double frontHu = table.firstHu() + front * table.cellHu();
      const double backHu = table.firstHu() + back * table.cellHu();
      const glm::dvec4 expected = numericPiece(lut, frontHu, backHu, table.lengthMm(layer));
      const double error = test::largestDifference(table.entry(layer, frontHu, backHu), expected);
      worst = std::max(worst, error);
      QVERIFY2(error <= 2e-4, qPrintable(QString("layer %1, nodes %2 -> %3: %4 off")
                                             .arg(layer)
                                             .arg(front)
                                             .arg(back)
                                             .arg(error)));
    }
    qInfo("nodes: largest difference %.2e", worst);
  }

  void piecesOfAnyLengthAreTheIntegral() {
    const ClassificationLut lut(smoothState(), LutPurpose::Compositing);
    const PreintegrationTable table(lut, 1.5);
    double worst = 0.0;
    for (int trial = 0; trial < 400; ++trial) {
      const double frontHu = uniform(-700.0, 900.0);  // beyond the window's ends too
      const double backHu = frontHu + uniform(-600.0, 600.0);
      const double length = trial % 3 == 0 ? 1.5 : uniform(0.0, 1.5);
      const glm::dvec4 expected = numericPiece(lut, frontHu, backHu, length);
      const double error = test::largestDifference(table.piece(frontHu, backHu, length), expected);
      worst = std::max(worst, error);
      QVERIFY2(error <= 5e-4, qPrintable(QString("%1 -> %2 HU over %3 mm: %4 off")
                                             .arg(frontHu)
                                             .arg(backHu)
                                             .arg(length)
                                             .arg(error)));
    }
    qInfo("pieces: largest difference %.2e", worst);
  }

  void constantHuIsTheMidpointRule() {
    const ClassificationLut lut(peakedState(), LutPurpose::Compositing);
    const PreintegrationTable table(lut, 0.8);
    for (const double hu : {-150.0, 206.0, 207.3, 550.0}) {
      for (const double length : {0.8, 0.31}) {
        const glm::dvec4 midpoint =
            Compositing::correctOpacity(lut.sample(hu), length, lut.unitDistanceMm());
        QCOMPARE(test::largestDifference(table.piece(hu, hu, length), midpoint), 0.0);
      }
    }
  }

  void aPieceIsItsTwoHalves() {
    const ClassificationLut lut(smoothState(), LutPurpose::Compositing);
    const PreintegrationTable table(lut, 2.0);
    for (int trial = 0; trial < 200; ++trial) {
      const double frontHu = uniform(-500.0, 700.0);
      const double backHu = frontHu + uniform(-400.0, 400.0);
      const double length = uniform(0.1, 2.0);
      const double cut = uniform(0.2, 0.8);
      const double cutHu = frontHu + cut * (backHu - frontHu);
      glm::dvec4 halves(0.0);
      Compositing::over(halves, table.piece(frontHu, cutHu, cut * length));
      Compositing::over(halves, table.piece(cutHu, backHu, (1.0 - cut) * length));
      QVERIFY2(test::largestDifference(halves, table.piece(frontHu, backHu, length)) <= 4e-3,
               qPrintable(QString("%1 -> %2 HU cut at %3").arg(frontHu).arg(backHu).arg(cut)));
    }
  }

  // A piece between two transparent HU can cross a visible range: only a range that holds both
  // ends and one cell either side tells that the piece is transparent.
  void transparencyCoversTheRangeBetweenTheEnds() {
    const ClassificationLut lut(peakedState(), LutPurpose::Compositing);
    const PreintegrationTable table(lut, 1.0);
    QVERIFY(lut.transparentBetween(100.0, 150.0));
    QVERIFY(lut.transparentBetween(220.0, 280.0));
    QVERIFY(table.piece(150.0, 250.0, 1.0).a > 0.02);  // through the 206 HU peak
    QVERIFY(!table.transparentBetween(150.0, 250.0));
    QVERIFY(table.transparentBetween(20.0, 190.0));
    QVERIFY(!table.transparentBetween(20.0, 202.0));  // within a cell of the peak's foot
    QCOMPARE(table.piece(20.0, 190.0, 1.0), glm::dvec4(0.0));
  }

  // Built whenever the transfer function, window or step changes: it must take an interactive
  // moment. Stated in docs/rendering.md; here only a loose bound on a shared machine.
  void buildsInAnInteractiveMoment() {
    const ClassificationLut lut(peakedState(), LutPurpose::Compositing);
    QElapsedTimer timer;
    timer.start();
    const PreintegrationTable table(lut, 0.5);
    const qint64 ms = timer.elapsed();
    qInfo("%d x %d nodes x %d lengths (%zu bytes) built in %lld ms", table.nodes(), table.nodes(),
          PreintegrationTable::kLengths, table.entries().size() * sizeof(glm::vec4), ms);
    QVERIFY(ms < 3000);
  }
};

QTEST_MAIN(PreintegrationTableTest)
#include "PreintegrationTableTest.moc"
