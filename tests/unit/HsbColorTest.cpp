// HSB and the colour adjustment (core/reference/HsbColor) against hand-computed values.
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "LargestDifference.h"
#include "Mismatches.h"
#include "NumberText.h"
#include "reference/HsbColor.h"

using namespace diaphane;
using namespace diaphane::reference;

namespace {

using test::Mismatches;

}  // namespace

class HsbColorTest : public QObject {
  Q_OBJECT
 private slots:
  // RGB -> HSB -> RGB is the identity (1e-12: a handful of operations in double), and HSB is in
  // range, on random colours plus greys, primaries and the colours on the hue sectors' borders.
  void hsbRoundTrip() {
    std::mt19937_64 random(1);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<glm::dvec3> colours = {{0, 0, 0}, {1, 1, 1},    {0.5, 0.5, 0.5}, {1, 0, 0},
                                       {0, 1, 0}, {0, 0, 1},    {1, 1, 0},       {0, 1, 1},
                                       {1, 0, 1}, {1, 0.5, 0.5}};
    for (int i = 0; i < 20000; ++i) colours.emplace_back(unit(random), unit(random), unit(random));
    Mismatches mismatches;
    for (const glm::dvec3& rgb : colours) {
      const glm::dvec3 hsb = HsbColor::fromRgb(rgb);
      const glm::dvec3 back = HsbColor::toRgb(hsb);
      mismatches.require(
          test::largestDifference(back, rgb) <= 1e-12 && hsb.x >= 0.0 && hsb.x < 360.0 &&
              hsb.y >= 0.0 && hsb.y <= 1.0 && hsb.z >= 0.0 && hsb.z <= 1.0,
          [&] {
            return test::numberText("(%.17g, %.17g, %.17g) came back off by %g", rgb.r, rgb.g,
                                    rgb.b, test::largestDifference(back, rgb));
          });
    }
    QVERIFY2(mismatches.none(), mismatches.summary().c_str());
    QVERIFY(test::largestDifference(HsbColor::fromRgb({1.0, 0.0, 0.0}), {0.0, 1.0, 1.0}) < 1e-12);
    QVERIFY(test::largestDifference(HsbColor::fromRgb({0.0, 0.5, 0.0}), {120.0, 1.0, 0.5}) < 1e-12);
    QVERIFY(test::largestDifference(HsbColor::fromRgb({0.0, 0.0, 1.0}), {240.0, 1.0, 1.0}) < 1e-12);
  }

  // Each adjustment does what ColorAdjustment.h says.
  void hsbAdjustments() {
    const auto adjusted = [](const glm::dvec3& rgb, double hue, double saturation,
                             double brightness, double contrast) {
      return HsbColor::adjust(rgb, ColorAdjustment{hue, saturation, brightness, contrast});
    };
    const glm::dvec3 red{1.0, 0.0, 0.0};
    // The hue is added and wraps around.
    QVERIFY(test::largestDifference(adjusted(red, 120.0, 1.0, 0.0, 1.0), {0.0, 1.0, 0.0}) < 1e-12);
    QVERIFY(test::largestDifference(adjusted(red, 240.0, 1.0, 0.0, 1.0), {0.0, 0.0, 1.0}) < 1e-12);
    QVERIFY(test::largestDifference(adjusted(red, -240.0, 1.0, 0.0, 1.0), {0.0, 1.0, 0.0}) < 1e-12);
    QVERIFY(test::largestDifference(adjusted(red, 480.0, 1.0, 0.0, 1.0), {0.0, 1.0, 0.0}) < 1e-12);
    // The saturation multiplies: 0 gives the grey of the brightness (the largest channel).
    QVERIFY(test::largestDifference(adjusted({0.8, 0.3, 0.1}, 0.0, 0.0, 0.0, 1.0),
                                    {0.8, 0.8, 0.8}) < 1e-12);
    QVERIFY(test::largestDifference(adjusted(red, 0.0, 0.5, 0.0, 1.0), {1.0, 0.5, 0.5}) < 1e-12);
    // The brightness is added.
    QVERIFY(test::largestDifference(adjusted({0.5, 0.5, 0.5}, 0.0, 1.0, 0.2, 1.0),
                                    {0.7, 0.7, 0.7}) < 1e-12);
    QVERIFY(test::largestDifference(adjusted({0.5, 0.25, 0.0}, 0.0, 1.0, 0.2, 1.0),
                                    {0.7, 0.35, 0.0}) < 1e-12);
    // The contrast scales the brightness about 0.5, clamped to 0..1.
    QVERIFY(test::largestDifference(adjusted({0.75, 0.75, 0.75}, 0.0, 1.0, 0.0, 2.0),
                                    {1.0, 1.0, 1.0}) < 1e-12);
    QVERIFY(test::largestDifference(adjusted({0.25, 0.25, 0.25}, 0.0, 1.0, 0.0, 2.0),
                                    {0.0, 0.0, 0.0}) < 1e-12);
    QVERIFY(test::largestDifference(adjusted({0.5, 0.5, 0.5}, 0.0, 1.0, 0.0, 2.0),
                                    {0.5, 0.5, 0.5}) < 1e-12);
    QVERIFY(test::largestDifference(adjusted({0.6, 0.6, 0.6}, 0.0, 1.0, 0.0, 2.0),
                                    {0.7, 0.7, 0.7}) < 1e-12);
    // In the order of docs/rendering.md: brightness shifted, then contrast about 0.5 (grey 0.5 +
    // 0.1 = 0.6, stretched to 0.7; the other way round would give 0.6). And a hue or saturation
    // change of a grey does nothing.
    QVERIFY(test::largestDifference(adjusted({0.5, 0.5, 0.5}, 0.0, 1.0, 0.1, 2.0),
                                    {0.7, 0.7, 0.7}) < 1e-12);
    QVERIFY(test::largestDifference(adjusted({0.4, 0.4, 0.4}, 77.0, 3.0, 0.0, 1.0),
                                    {0.4, 0.4, 0.4}) < 1e-12);
    // The defaults change nothing, exactly.
    QVERIFY(HsbColor::adjust({0.3, 0.6, 0.9}, ColorAdjustment{}) == glm::dvec3(0.3, 0.6, 0.9));
  }
};

QTEST_GUILESS_MAIN(HsbColorTest)
#include "HsbColorTest.moc"
