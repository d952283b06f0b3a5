// The classification table (core/reference/ClassificationLut, twin of
// snippets/classification.glsl) against hand-computed values: windowing, premultiplication,
// the spacing, a one-HU spike, the greyscale ramp and the maximum-intensity table.
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "LargestDifference.h"
#include "Mismatches.h"
#include "NumberText.h"
#include "SyntheticScenes.h"
#include "reference/ClassificationLut.h"

using namespace diaphane;
using namespace diaphane::reference;

namespace {

using test::Mismatches;

// Piecewise linear between control points, constant beyond the ends (no ties), straight RGBA.
glm::dvec4 transferFunctionAt(const std::vector<TransferFunctionPoint>& points, double hu) {
  if (hu <= points.front().hu) return glm::dvec4(points.front().rgba);
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    if (hu <= points[i + 1].hu) {
      const double f = (hu - points[i].hu) / (points[i + 1].hu - points[i].hu);
      return glm::dvec4(points[i].rgba) * (1.0 - f) + glm::dvec4(points[i + 1].rgba) * f;
    }
  }
  return glm::dvec4(points.back().rgba);
}

}  // namespace

class ClassificationLutTest : public QObject {
  Q_OBJECT
 private slots:
  // Windowing: HU outside [level - width/2, level + width/2] is transparent whatever the transfer
  // function says; the window's own ends are inside.
  void lutWindowingMakesOutsideTransparent() {
    const glm::vec4 colour{1.0F, 0.5F, 0.2F, 0.4F};
    const VisualState state =
        test::stateWithTransferFunction({40.0, 400.0}, {{-1000.0, colour}, {1000.0, colour}});
    const ClassificationLut lut(state, LutPurpose::Compositing);
    QVERIFY(std::abs(lut.firstHu() - -160.0) < 1e-9);
    QVERIFY(std::abs(lut.lastHu() - 240.0) < 1e-9);
    for (const double hu : {-1e6, -1000.0, -160.001, 240.001, 1000.0, 1e6}) {
      QVERIFY2(lut.sample(hu) == glm::dvec4(0.0),
               test::numberText("HU %g is outside the window", hu).c_str());
    }
    // Inside (ends included): the TF's colour, premultiplied; float table, so 1e-6.
    const glm::dvec4 expected{1.0 * 0.4, 0.5 * 0.4, 0.2 * 0.4, 0.4};
    for (const double hu : {-160.0, -100.3, 40.0, 239.99, 240.0}) {
      QVERIFY2(test::largestDifference(lut.sample(hu), expected) < 1e-6,
               test::numberText("HU %g is inside the window", hu).c_str());
    }
  }

  // Every entry is premultiplied: (rgb a, a) of the straight TF value at its HU (to float
  // precision, 1e-6), so rgb <= a; between entries, `sample` interpolates linearly (1e-12).
  void lutEntriesArePremultiplied() {
    const std::vector<TransferFunctionPoint> points = {{-100.0, {0.2F, 0.4F, 0.6F, 0.0F}},
                                                       {0.0, {1.0F, 0.5F, 0.0F, 0.3F}},
                                                       {150.0, {0.1F, 0.9F, 0.3F, 0.8F}}};
    const VisualState state = test::stateWithTransferFunction({0.0, 400.0}, points);
    const ClassificationLut lut(state, LutPurpose::Compositing);
    Mismatches mismatches;
    for (int i = 0; i < lut.entryCount(); ++i) {
      const double hu = lut.firstHu() + lut.spacingHu() * i;
      const glm::dvec4 straight = transferFunctionAt(points, hu);
      const glm::dvec4 expected{glm::dvec3(straight) * straight.a, straight.a};
      const glm::dvec4 entry(lut.entries()[static_cast<std::size_t>(i)]);
      mismatches.require(test::largestDifference(entry, expected) < 1e-6 &&
                             entry.r <= entry.a + 1e-7 && entry.g <= entry.a + 1e-7 &&
                             entry.b <= entry.a + 1e-7,
                         [&] {
                           return test::numberText("entry at HU %g: alpha %g, expected %g", hu,
                                                   entry.a, expected.a);
                         });
      if (i + 1 < lut.entryCount()) {
        const glm::dvec4 next(lut.entries()[static_cast<std::size_t>(i + 1)]);
        const glm::dvec4 between = lut.sample(hu + 0.3 * lut.spacingHu());
        mismatches.require(test::largestDifference(between, 0.7 * entry + 0.3 * next) < 1e-12,
                           [&] { return test::numberText("interpolation after HU %g", hu); });
      }
    }
    QVERIFY2(mismatches.none(), mismatches.summary().c_str());
  }

  // docs/rendering.md: the table spans the window at <= 0.25 HU per entry, up to 16384 entries;
  // beyond a width of 16383 / 4 HU the cap wins.
  void lutSpacingIsAtMostAQuarterHu() {
    for (const double width : {1.0, 2.5, 333.3, 400.0, 2000.0, 4000.0, 4095.75}) {
      const VisualState state =
          test::stateWithTransferFunction({40.0, width}, {{0.0, {1.0F, 1.0F, 1.0F, 0.5F}}});
      const ClassificationLut lut(state, LutPurpose::Compositing);
      QVERIFY2(lut.spacingHu() <= 0.25 + 1e-12,
               test::numberText("width %g: spacing %g", width, lut.spacingHu()).c_str());
      QCOMPARE(lut.entryCount(), static_cast<int>(std::ceil(width / 0.25 - 1e-9)) + 1);
      QVERIFY(std::abs(lut.lastHu() - (40.0 + 0.5 * width)) < 1e-9);
    }
    for (const double width : {5000.0, 1e5}) {
      const VisualState state =
          test::stateWithTransferFunction({40.0, width}, {{0.0, {1.0F, 1.0F, 1.0F, 0.5F}}});
      const ClassificationLut lut(state, LutPurpose::Compositing);
      QCOMPARE(lut.entryCount(), ClassificationLut::kDefaultMaxEntries);
      QVERIFY(std::abs(lut.spacingHu() - width / (ClassificationLut::kDefaultMaxEntries - 1)) <
              1e-9);
    }
  }

  // A plateau 1 HU wide (TF steps up and down by ties) of alpha 0.8 is resolved: with <= 0.25 HU
  // spacing at least three entries fall on it, so the peak is reached (within 1 %) and the
  // region above half the peak is 1 HU wide to within one spacing. The window is 333.3 HU wide
  // so that entries do not line up with the plateau's ends. A 32-entry table of the same window
  // (10.75 HU apart) misses it entirely, which shows the check can fail. (A tent 1 HU wide at
  // its base could only be guaranteed 75 % of its peak at this spacing.)
  void lutResolvesAOneHuSpike() {
    const glm::vec4 clear{1.0F, 1.0F, 1.0F, 0.0F};
    const glm::vec4 spike{1.0F, 0.2F, 0.2F, 0.8F};
    const VisualState state = test::stateWithTransferFunction(
        {40.0, 333.3},
        {{0.0, clear}, {57.3, clear}, {57.3, spike}, {58.3, spike}, {58.3, clear}, {400.0, clear}});
    const auto peakAndWidth = [&](const ClassificationLut& lut) {
      double peak = 0.0;
      double above = 0.0;
      constexpr double kScan = 0.001;
      for (double hu = 50.0; hu < 66.0; hu += kScan) {
        const double alpha = lut.sample(hu).a;
        peak = std::max(peak, alpha);
        if (alpha > 0.4) above += kScan;
      }
      return std::pair{peak, above};
    };
    const ClassificationLut lut(state, LutPurpose::Compositing);
    const auto [peak, width] = peakAndWidth(lut);
    QVERIFY2(peak >= 0.99 * 0.8, test::numberText("peak %g", peak).c_str());
    QVERIFY2(std::abs(width - 1.0) <= lut.spacingHu(),
             test::numberText("width above half the peak %g HU", width).c_str());
    const ClassificationLut coarse(state, LutPurpose::Compositing, 32);
    QVERIFY2(coarse.spacingHu() > 10.0, test::numberText("spacing %g", coarse.spacingHu()).c_str());
    QVERIFY2(peakAndWidth(coarse).first < 0.99 * 0.8,
             "a coarse table resolves the spike: the check is void");
  }

  // With the transfer function off: the window's greyscale ramp g = (HU - low) / width, alpha
  // g * greyscaleOpacity, premultiplied (g * alpha). The table interpolates the quadratic
  // g * alpha linearly: error <= spacing^2 / 8 * 2 opacity / width^2, ~1e-8 here; floats 1e-7.
  void lutGreyscaleRampWhenTransferFunctionIsOff() {
    for (const float opacity : {0.05F, 0.3F}) {
      VisualState state;
      state.windowing = {40.0, 400.0};
      state.transferFunction.enabled = false;
      state.transferFunction.greyscaleOpacity = opacity;
      const ClassificationLut lut(state, LutPurpose::Compositing);
      for (double hu = -160.0; hu <= 240.0; hu += 7.3) {
        const double grey = (hu + 160.0) / 400.0;
        const double alpha = grey * static_cast<double>(opacity);
        const glm::dvec4 expected{grey * alpha, grey * alpha, grey * alpha, alpha};
        QVERIFY2(test::largestDifference(lut.sample(hu), expected) < 1e-6,
                 test::numberText("HU %g", hu).c_str());
      }
      QVERIFY(lut.sample(-161.0) == glm::dvec4(0.0));
      QVERIFY(lut.sample(241.0) == glm::dvec4(0.0));
    }
  }

  // For MIP the window maps HU to opaque grey and clamps outside: black below, white above; the
  // colour adjustment applies (brightness +0.2 makes mid-grey 0.7).
  void lutForMaximumIntensityClamps() {
    VisualState state;
    state.windowing = {40.0, 400.0};
    const ClassificationLut lut(state, LutPurpose::MaximumIntensity);
    QVERIFY(test::largestDifference(lut.sample(-1000.0), {0.0, 0.0, 0.0, 1.0}) < 1e-12);
    QVERIFY(test::largestDifference(lut.sample(-160.0), {0.0, 0.0, 0.0, 1.0}) < 1e-12);
    QVERIFY(test::largestDifference(lut.sample(1000.0), {1.0, 1.0, 1.0, 1.0}) < 1e-12);
    QVERIFY(test::largestDifference(lut.sample(240.0), {1.0, 1.0, 1.0, 1.0}) < 1e-12);
    QVERIFY(test::largestDifference(lut.sample(140.0), {0.75, 0.75, 0.75, 1.0}) < 1e-6);
    state.colorAdjustment.brightness = 0.2;
    const ClassificationLut brighter(state, LutPurpose::MaximumIntensity);
    QVERIFY(test::largestDifference(brighter.sample(40.0), {0.7, 0.7, 0.7, 1.0}) < 1e-6);
    QVERIFY(test::largestDifference(brighter.sample(-1000.0), {0.2, 0.2, 0.2, 1.0}) < 1e-6);
  }
};

QTEST_GUILESS_MAIN(ClassificationLutTest)
#include "ClassificationLutTest.moc"
