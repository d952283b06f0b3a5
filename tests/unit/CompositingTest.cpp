// The compositing operators (core/reference/Compositing, twin of snippets/compositing.glsl)
// against closed forms: over is associative, opacity correction composes, the early stop is safe,
// the jitter is deterministic and uniform. Random inputs come from fixed seeds.
#include <QtTest>
#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "LargestDifference.h"
#include "Mismatches.h"
#include "NumberText.h"
#include "reference/Compositing.h"

using namespace diaphane;
using namespace diaphane::reference;

namespace {

using test::Mismatches;

glm::dvec4 randomPremultiplied(std::mt19937_64& random) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double alpha = unit(random);
  return {unit(random) * alpha, unit(random) * alpha, unit(random) * alpha, alpha};
}

}  // namespace

class CompositingTest : public QObject {
  Q_OBJECT
 private slots:
  // Front to back, (a over b) over c == a over (b over c) on premultiplied colours; to 1e-12
  // (each side is a few multiply-adds of numbers <= 1).
  void overIsAssociative() {
    std::mt19937_64 random(2);
    Mismatches mismatches;
    for (int i = 0; i < 10000; ++i) {
      const glm::dvec4 a = randomPremultiplied(random);
      const glm::dvec4 b = randomPremultiplied(random);
      const glm::dvec4 c = randomPremultiplied(random);
      glm::dvec4 left = a;
      Compositing::over(left, b);
      Compositing::over(left, c);
      glm::dvec4 behind = b;
      Compositing::over(behind, c);
      glm::dvec4 right = a;
      Compositing::over(right, behind);
      mismatches.require(test::largestDifference(left, right) <= 1e-12, [&] {
        return test::numberText("off by %g", test::largestDifference(left, right));
      });
      // And it is the closed form of two layers.
      glm::dvec4 two = a;
      Compositing::over(two, b);
      mismatches.require(test::largestDifference(two, a + (1.0 - a.a) * b) <= 1e-15,
                         [&] { return std::string("a over b"); });
    }
    QVERIFY2(mismatches.none(), mismatches.summary().c_str());
  }

  // A slab cut into n pieces and composited equals one piece of the summed length: the
  // transmittances (1 - a)^(l_i / unit) multiply. To 1e-12 (n <= 60 pieces of a few roundings).
  // Alpha 0 stays clear, alpha 1 stays opaque whatever the length.
  void opacityCorrectionComposes() {
    std::mt19937_64 random(3);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Mismatches mismatches;
    for (int i = 0; i < 5000; ++i) {
      const glm::dvec4 sample = randomPremultiplied(random);
      const double unitMm = 0.25 + 3.0 * unit(random);
      const int pieces = 1 + static_cast<int>(unit(random) * 60.0);
      glm::dvec4 accumulated(0.0);
      double length = 0.0;
      for (int k = 0; k < pieces; ++k) {
        const double piece = 2.0 * unit(random);
        length += piece;
        Compositing::over(accumulated, Compositing::correctOpacity(sample, piece, unitMm));
      }
      const glm::dvec4 whole = Compositing::correctOpacity(sample, length, unitMm);
      mismatches.require(test::largestDifference(accumulated, whole) <= 1e-12, [&] {
        return test::numberText("%g pieces off by %g", pieces,
                                test::largestDifference(accumulated, whole));
      });
      const double expectedAlpha = 1.0 - std::pow(1.0 - sample.a, length / unitMm);
      mismatches.require(
          std::abs(whole.a - expectedAlpha) <= 1e-14 &&
              test::largestDifference(glm::dvec3(whole),
                                      glm::dvec3(sample) * (expectedAlpha / sample.a)) <= 1e-12,
          [&] {
            return test::numberText("closed form for alpha %g, length %g", sample.a, length);
          });
    }
    QVERIFY2(mismatches.none(), mismatches.summary().c_str());
    QVERIFY(Compositing::correctOpacity({0.0, 0.0, 0.0, 0.0}, 3.0, 1.0) == glm::dvec4(0.0));
    QVERIFY(Compositing::correctOpacity({0.2, 0.4, 0.6, 1.0}, 0.1, 1.0) ==
            glm::dvec4(0.2, 0.4, 0.6, 1.0));
    QVERIFY(test::largestDifference(Compositing::correctOpacity({0.1, 0.2, 0.3, 0.5}, 1.0, 1.0),
                                    {0.1, 0.2, 0.3, 0.5}) < 1e-15);
  }

  // restCannotChange8Bit may say "stop" only when nothing behind can change the 8-bit image:
  // whatever lies behind adds some r in [0, 1 - A] to each channel (its premultiplied colour is
  // at most its alpha, times the remaining transmittance). Brute force over many r per channel
  // (and the ends) on accumulations built by compositing random samples, many of them nearly
  // opaque and sitting just below a rounding boundary. When it says "go on", some r must
  // change a channel (r = 1 - A, rounding being monotone), or the early stop would be wasted.
  void earlyStopIsSafe() {
    std::mt19937_64 random(4);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const auto byte = [](double value) { return std::lround(std::clamp(value, 0.0, 1.0) * 255.0); };
    Mismatches mismatches;
    int stops = 0, goes = 0, stopsNearBoundary = 0;
    for (int i = 0; i < 20000; ++i) {
      glm::dvec4 accumulated(0.0);
      const int layers = 1 + static_cast<int>(unit(random) * 8.0);
      for (int k = 0; k < layers; ++k) Compositing::over(accumulated, randomPremultiplied(random));
      if (i % 2 == 0) {
        // Nearly opaque, with the colour close under a rounding boundary (k + 0.5) / 255.
        const double rest = std::pow(10.0, -1.5 - 3.5 * unit(random));
        accumulated.a = 1.0 - rest;
        for (int channel = 0; channel < 3; ++channel) {
          const double boundary = (std::floor(unit(random) * 254.0) + 0.5) / 255.0;
          accumulated[channel] =
              std::clamp(boundary - 2.0 * rest * unit(random), 0.0, accumulated.a);
        }
      }
      const double rest = 1.0 - accumulated.a;
      if (Compositing::restCannotChange8Bit(accumulated)) {
        ++stops;
        bool nearBoundary = false;
        for (int channel = 0; channel < 3; ++channel) {
          const double value = accumulated[channel];
          nearBoundary = nearBoundary || byte(value + 2.0 * rest) != byte(value);
          for (int trial = 0; trial <= 200; ++trial) {
            const double r = trial == 200 ? rest : (trial == 0 ? 0.0 : rest * unit(random));
            mismatches.require(byte(value + r) == byte(value), [&] {
              return test::numberText("stopped at C %.17g, A %.17g, but r %g changes the byte",
                                      value, accumulated.a, r);
            });
          }
        }
        if (nearBoundary) ++stopsNearBoundary;
      } else {
        ++goes;
        bool changes = false;
        for (int channel = 0; channel < 3; ++channel) {
          changes = changes || byte(accumulated[channel] + rest) != byte(accumulated[channel]);
        }
        mismatches.require(changes, [&] {
          return test::numberText("went on at A %.17g though nothing can change", accumulated.a);
        });
      }
    }
    QVERIFY2(mismatches.none(), mismatches.summary().c_str());
    QVERIFY(stops > 2000);
    QVERIFY(goes > 2000);
    QVERIFY(stopsNearBoundary > 200);  // cases where twice the rest would have changed a byte
  }

  // The jitter is in [0, 1), a function of (x, y, seed) only, and roughly uniform: 65536 pixels
  // in 16 bins, each within 10 % of 4096 (the binomial standard deviation is 62, so 6.5 sigma),
  // mean within 0.01 of 0.5, and another seed gives other values.
  void jitterIsDeterministicAndUniform() {
    std::array<int, 16> bins{};
    double sum = 0.0;
    int sameAcrossSeeds = 0;
    Mismatches mismatches;
    for (std::uint32_t y = 0; y < 256; ++y) {
      for (std::uint32_t x = 0; x < 256; ++x) {
        const double j = Compositing::jitter(x, y, 7);
        mismatches.require(j >= 0.0 && j < 1.0 && j == Compositing::jitter(x, y, 7),
                           [&] { return test::numberText("jitter(%g, %g) = %g", x, y, j); });
        ++bins[static_cast<std::size_t>(std::clamp(static_cast<int>(j * 16.0), 0, 15))];
        sum += j;
        if (Compositing::jitter(x, y, 8) == j) ++sameAcrossSeeds;
      }
    }
    QVERIFY2(mismatches.none(), mismatches.summary().c_str());
    for (const int count : bins)
      QVERIFY2(std::abs(count - 4096) < 410, test::numberText("bin of %g", count).c_str());
    QVERIFY(std::abs(sum / 65536.0 - 0.5) < 0.01);
    QVERIFY(sameAcrossSeeds < 16);
    // Neighbouring pixels are not correlated along a row.
    double correlation = 0.0;
    for (std::uint32_t x = 0; x + 1 < 4096; ++x) {
      correlation +=
          (Compositing::jitter(x, 3, 7) - 0.5) * (Compositing::jitter(x + 1, 3, 7) - 0.5);
    }
    QVERIFY(std::abs(correlation / 4095.0) < 0.01);  // 1/12 for identical neighbours
  }
};

QTEST_GUILESS_MAIN(CompositingTest)
#include "CompositingTest.moc"
