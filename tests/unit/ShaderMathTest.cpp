// The CPU twins of the shader math (core/reference), each against hand-computed values, closed
// forms or brute force: the classification table, HSB and the colour adjustment, the compositing
// operators, the ray clipper and the triangle BVH. Random inputs come from fixed seeds, so every
// run checks the same cases.
#include <QtTest>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "BruteForceCrossings.h"
#include "Mismatches.h"
#include "SyntheticScenes.h"
#include "reference/ClassificationLut.h"
#include "reference/Compositing.h"
#include "reference/HsbColor.h"
#include "reference/PixelRay.h"
#include "reference/RayClipper.h"
#include "reference/TriangleBvh.h"

using namespace diaphane;
using namespace diaphane::reference;

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
const double kSqrt2 = std::sqrt(2.0);

using test::Mismatches;

// A message from a printf format with up to four numbers (all passed as double).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
std::string text(const char* format, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, format, a, b, c, d);
  return buffer;
}
#pragma GCC diagnostic pop

double maxAbs(const glm::dvec4& a, const glm::dvec4& b) {
  const glm::dvec4 d = glm::abs(a - b);
  return std::max({d.x, d.y, d.z, d.w});
}

double maxAbs(const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 d = glm::abs(a - b);
  return std::max({d.x, d.y, d.z});
}

VisualState stateWith(const Windowing& windowing, const std::vector<TransferFunctionPoint>& points) {
  VisualState state;
  state.windowing = windowing;
  state.transferFunction.enabled = true;
  state.transferFunction.points = points;
  return state;
}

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

PixelRay makeRay(const glm::dvec3& origin, const glm::dvec3& direction, double farT = 1000.0) {
  PixelRay ray;
  ray.origin = origin;
  ray.direction = glm::normalize(direction);
  ray.farT = farT;
  return ray;
}

bool near(const RayInterval& interval, double enter, double exit, double tolerance = 1e-9) {
  return std::abs(interval.enter - enter) <= tolerance && std::abs(interval.exit - exit) <= tolerance;
}

std::string describe(const RayInterval& interval) {
  return text("[%.15g, %.15g]", interval.enter, interval.exit);
}

glm::dvec4 randomPremultiplied(std::mt19937_64& random) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double alpha = unit(random);
  return {unit(random) * alpha, unit(random) * alpha, unit(random) * alpha, alpha};
}

using test::Crossing;

std::vector<Crossing> bruteForce(const std::vector<const Mesh*>& meshes, const std::vector<bool>& drawn,
                                 const PixelRay& ray, double tMin, double tMax, bool& ambiguous) {
  return test::bruteForceCrossings(meshes, drawn, ray, tMin, tMax, ambiguous);
}

}  // namespace

class ShaderMathTest : public QObject {
  Q_OBJECT
 private slots:
  // ----- ClassificationLut ---------------------------------------------------------------------

  // Windowing: HU outside [level - width/2, level + width/2] is transparent whatever the transfer
  // function says; the window's own ends are inside.
  void lutWindowingMakesOutsideTransparent() {
    const glm::vec4 colour{1.0F, 0.5F, 0.2F, 0.4F};
    const VisualState state = stateWith({40.0, 400.0}, {{-1000.0, colour}, {1000.0, colour}});
    const ClassificationLut lut(state, LutPurpose::Compositing);
    QVERIFY(std::abs(lut.firstHu() - -160.0) < 1e-9);
    QVERIFY(std::abs(lut.lastHu() - 240.0) < 1e-9);
    for (const double hu : {-1e6, -1000.0, -160.001, 240.001, 1000.0, 1e6}) {
      QVERIFY2(lut.sample(hu) == glm::dvec4(0.0), text("HU %g is outside the window", hu).c_str());
    }
    // Inside (ends included): the TF's colour, premultiplied; float table, so 1e-6.
    const glm::dvec4 expected{1.0 * 0.4, 0.5 * 0.4, 0.2 * 0.4, 0.4};
    for (const double hu : {-160.0, -100.3, 40.0, 239.99, 240.0}) {
      QVERIFY2(maxAbs(lut.sample(hu), expected) < 1e-6, text("HU %g is inside the window", hu).c_str());
    }
  }

  // Every entry is premultiplied: (rgb a, a) of the straight TF value at its HU (to float
  // precision, 1e-6), so rgb <= a; between entries, `sample` interpolates linearly (1e-12).
  void lutEntriesArePremultiplied() {
    const std::vector<TransferFunctionPoint> points = {{-100.0, {0.2F, 0.4F, 0.6F, 0.0F}},
                                                       {0.0, {1.0F, 0.5F, 0.0F, 0.3F}},
                                                       {150.0, {0.1F, 0.9F, 0.3F, 0.8F}}};
    const VisualState state = stateWith({0.0, 400.0}, points);
    const ClassificationLut lut(state, LutPurpose::Compositing);
    Mismatches mismatches;
    for (int i = 0; i < lut.entryCount(); ++i) {
      const double hu = lut.firstHu() + lut.spacingHu() * i;
      const glm::dvec4 straight = transferFunctionAt(points, hu);
      const glm::dvec4 expected{glm::dvec3(straight) * straight.a, straight.a};
      const glm::dvec4 entry(lut.entries()[static_cast<std::size_t>(i)]);
      mismatches.require(maxAbs(entry, expected) < 1e-6 && entry.r <= entry.a + 1e-7 &&
                             entry.g <= entry.a + 1e-7 && entry.b <= entry.a + 1e-7,
                         [&] { return text("entry at HU %g: alpha %g, expected %g", hu, entry.a, expected.a); });
      if (i + 1 < lut.entryCount()) {
        const glm::dvec4 next(lut.entries()[static_cast<std::size_t>(i + 1)]);
        const glm::dvec4 between = lut.sample(hu + 0.3 * lut.spacingHu());
        mismatches.require(maxAbs(between, 0.7 * entry + 0.3 * next) < 1e-12,
                           [&] { return text("interpolation after HU %g", hu); });
      }
    }
    QVERIFY2(mismatches.none(), mismatches.summary().c_str());
  }

  // docs/rendering.md: the table spans the window at <= 0.25 HU per entry, up to 16384 entries;
  // beyond a width of 16383 / 4 HU the cap wins.
  void lutSpacingIsAtMostAQuarterHu() {
    for (const double width : {1.0, 2.5, 333.3, 400.0, 2000.0, 4000.0, 4095.75}) {
      const VisualState state = stateWith({40.0, width}, {{0.0, {1.0F, 1.0F, 1.0F, 0.5F}}});
      const ClassificationLut lut(state, LutPurpose::Compositing);
      QVERIFY2(lut.spacingHu() <= 0.25 + 1e-12, text("width %g: spacing %g", width, lut.spacingHu()).c_str());
      QCOMPARE(lut.entryCount(), static_cast<int>(std::ceil(width / 0.25 - 1e-9)) + 1);
      QVERIFY(std::abs(lut.lastHu() - (40.0 + 0.5 * width)) < 1e-9);
    }
    for (const double width : {5000.0, 1e5}) {
      const VisualState state = stateWith({40.0, width}, {{0.0, {1.0F, 1.0F, 1.0F, 0.5F}}});
      const ClassificationLut lut(state, LutPurpose::Compositing);
      QCOMPARE(lut.entryCount(), ClassificationLut::kDefaultMaxEntries);
      QVERIFY(std::abs(lut.spacingHu() - width / (ClassificationLut::kDefaultMaxEntries - 1)) < 1e-9);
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
    const VisualState state = stateWith({40.0, 333.3}, {{0.0, clear}, {57.3, clear}, {57.3, spike},
                                                        {58.3, spike}, {58.3, clear}, {400.0, clear}});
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
    QVERIFY2(peak >= 0.99 * 0.8, text("peak %g", peak).c_str());
    QVERIFY2(std::abs(width - 1.0) <= lut.spacingHu(), text("width above half the peak %g HU", width).c_str());
    const ClassificationLut coarse(state, LutPurpose::Compositing, 32);
    QVERIFY2(coarse.spacingHu() > 10.0, text("spacing %g", coarse.spacingHu()).c_str());
    QVERIFY2(peakAndWidth(coarse).first < 0.99 * 0.8, "a coarse table resolves the spike: the check is void");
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
        QVERIFY2(maxAbs(lut.sample(hu), expected) < 1e-6, text("HU %g", hu).c_str());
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
    QVERIFY(maxAbs(lut.sample(-1000.0), {0.0, 0.0, 0.0, 1.0}) < 1e-12);
    QVERIFY(maxAbs(lut.sample(-160.0), {0.0, 0.0, 0.0, 1.0}) < 1e-12);
    QVERIFY(maxAbs(lut.sample(1000.0), {1.0, 1.0, 1.0, 1.0}) < 1e-12);
    QVERIFY(maxAbs(lut.sample(240.0), {1.0, 1.0, 1.0, 1.0}) < 1e-12);
    QVERIFY(maxAbs(lut.sample(140.0), {0.75, 0.75, 0.75, 1.0}) < 1e-6);
    state.colorAdjustment.brightness = 0.2;
    const ClassificationLut brighter(state, LutPurpose::MaximumIntensity);
    QVERIFY(maxAbs(brighter.sample(40.0), {0.7, 0.7, 0.7, 1.0}) < 1e-6);
    QVERIFY(maxAbs(brighter.sample(-1000.0), {0.2, 0.2, 0.2, 1.0}) < 1e-6);
  }

  // ----- HsbColor ------------------------------------------------------------------------------

  // RGB -> HSB -> RGB is the identity (1e-12: a handful of operations in double), and HSB is in
  // range, on random colours plus greys, primaries and the colours on the hue sectors' borders.
  void hsbRoundTrip() {
    std::mt19937_64 random(1);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<glm::dvec3> colours = {{0, 0, 0}, {1, 1, 1}, {0.5, 0.5, 0.5}, {1, 0, 0}, {0, 1, 0},
                                       {0, 0, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}, {1, 0.5, 0.5}};
    for (int i = 0; i < 20000; ++i) colours.emplace_back(unit(random), unit(random), unit(random));
    Mismatches mismatches;
    for (const glm::dvec3& rgb : colours) {
      const glm::dvec3 hsb = HsbColor::fromRgb(rgb);
      const glm::dvec3 back = HsbColor::toRgb(hsb);
      mismatches.require(maxAbs(back, rgb) <= 1e-12 && hsb.x >= 0.0 && hsb.x < 360.0 && hsb.y >= 0.0 &&
                             hsb.y <= 1.0 && hsb.z >= 0.0 && hsb.z <= 1.0,
                         [&] { return text("(%.17g, %.17g, %.17g) came back off by %g", rgb.r, rgb.g, rgb.b, maxAbs(back, rgb)); });
    }
    QVERIFY2(mismatches.none(), mismatches.summary().c_str());
    QVERIFY(maxAbs(HsbColor::fromRgb({1.0, 0.0, 0.0}), {0.0, 1.0, 1.0}) < 1e-12);
    QVERIFY(maxAbs(HsbColor::fromRgb({0.0, 0.5, 0.0}), {120.0, 1.0, 0.5}) < 1e-12);
    QVERIFY(maxAbs(HsbColor::fromRgb({0.0, 0.0, 1.0}), {240.0, 1.0, 1.0}) < 1e-12);
  }

  // Each adjustment does what ColorAdjustment.h says.
  void hsbAdjustments() {
    const auto adjusted = [](const glm::dvec3& rgb, double hue, double saturation, double brightness, double contrast) {
      return HsbColor::adjust(rgb, ColorAdjustment{hue, saturation, brightness, contrast});
    };
    const glm::dvec3 red{1.0, 0.0, 0.0};
    // The hue is added and wraps around.
    QVERIFY(maxAbs(adjusted(red, 120.0, 1.0, 0.0, 1.0), {0.0, 1.0, 0.0}) < 1e-12);
    QVERIFY(maxAbs(adjusted(red, 240.0, 1.0, 0.0, 1.0), {0.0, 0.0, 1.0}) < 1e-12);
    QVERIFY(maxAbs(adjusted(red, -240.0, 1.0, 0.0, 1.0), {0.0, 1.0, 0.0}) < 1e-12);
    QVERIFY(maxAbs(adjusted(red, 480.0, 1.0, 0.0, 1.0), {0.0, 1.0, 0.0}) < 1e-12);
    // The saturation multiplies: 0 gives the grey of the brightness (the largest channel).
    QVERIFY(maxAbs(adjusted({0.8, 0.3, 0.1}, 0.0, 0.0, 0.0, 1.0), {0.8, 0.8, 0.8}) < 1e-12);
    QVERIFY(maxAbs(adjusted(red, 0.0, 0.5, 0.0, 1.0), {1.0, 0.5, 0.5}) < 1e-12);
    // The brightness is added.
    QVERIFY(maxAbs(adjusted({0.5, 0.5, 0.5}, 0.0, 1.0, 0.2, 1.0), {0.7, 0.7, 0.7}) < 1e-12);
    QVERIFY(maxAbs(adjusted({0.5, 0.25, 0.0}, 0.0, 1.0, 0.2, 1.0), {0.7, 0.35, 0.0}) < 1e-12);
    // The contrast scales the brightness about 0.5, clamped to 0..1.
    QVERIFY(maxAbs(adjusted({0.75, 0.75, 0.75}, 0.0, 1.0, 0.0, 2.0), {1.0, 1.0, 1.0}) < 1e-12);
    QVERIFY(maxAbs(adjusted({0.25, 0.25, 0.25}, 0.0, 1.0, 0.0, 2.0), {0.0, 0.0, 0.0}) < 1e-12);
    QVERIFY(maxAbs(adjusted({0.5, 0.5, 0.5}, 0.0, 1.0, 0.0, 2.0), {0.5, 0.5, 0.5}) < 1e-12);
    QVERIFY(maxAbs(adjusted({0.6, 0.6, 0.6}, 0.0, 1.0, 0.0, 2.0), {0.7, 0.7, 0.7}) < 1e-12);
    // In the order of docs/rendering.md: brightness shifted, then contrast about 0.5 (grey 0.5 +
    // 0.1 = 0.6, stretched to 0.7; the other way round would give 0.6). And a hue or saturation
    // change of a grey does nothing.
    QVERIFY(maxAbs(adjusted({0.5, 0.5, 0.5}, 0.0, 1.0, 0.1, 2.0), {0.7, 0.7, 0.7}) < 1e-12);
    QVERIFY(maxAbs(adjusted({0.4, 0.4, 0.4}, 77.0, 3.0, 0.0, 1.0), {0.4, 0.4, 0.4}) < 1e-12);
    // The defaults change nothing, exactly.
    QVERIFY(HsbColor::adjust({0.3, 0.6, 0.9}, ColorAdjustment{}) == glm::dvec3(0.3, 0.6, 0.9));
  }

  // ----- Compositing ---------------------------------------------------------------------------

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
      mismatches.require(maxAbs(left, right) <= 1e-12, [&] { return text("off by %g", maxAbs(left, right)); });
      // And it is the closed form of two layers.
      glm::dvec4 two = a;
      Compositing::over(two, b);
      mismatches.require(maxAbs(two, a + (1.0 - a.a) * b) <= 1e-15, [&] { return std::string("a over b"); });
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
      mismatches.require(maxAbs(accumulated, whole) <= 1e-12, [&] { return text("%g pieces off by %g", pieces, maxAbs(accumulated, whole)); });
      const double expectedAlpha = 1.0 - std::pow(1.0 - sample.a, length / unitMm);
      mismatches.require(std::abs(whole.a - expectedAlpha) <= 1e-14 &&
                             maxAbs(glm::dvec3(whole), glm::dvec3(sample) * (expectedAlpha / sample.a)) <= 1e-12,
                         [&] { return text("closed form for alpha %g, length %g", sample.a, length); });
    }
    QVERIFY2(mismatches.none(), mismatches.summary().c_str());
    QVERIFY(Compositing::correctOpacity({0.0, 0.0, 0.0, 0.0}, 3.0, 1.0) == glm::dvec4(0.0));
    QVERIFY(Compositing::correctOpacity({0.2, 0.4, 0.6, 1.0}, 0.1, 1.0) == glm::dvec4(0.2, 0.4, 0.6, 1.0));
    QVERIFY(maxAbs(Compositing::correctOpacity({0.1, 0.2, 0.3, 0.5}, 1.0, 1.0), {0.1, 0.2, 0.3, 0.5}) < 1e-15);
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
          accumulated[channel] = std::clamp(boundary - 2.0 * rest * unit(random), 0.0, accumulated.a);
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
              return text("stopped at C %.17g, A %.17g, but r %g changes the byte", value, accumulated.a, r);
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
        mismatches.require(changes, [&] { return text("went on at A %.17g though nothing can change", accumulated.a); });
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
                           [&] { return text("jitter(%g, %g) = %g", x, y, j); });
        ++bins[static_cast<std::size_t>(std::clamp(static_cast<int>(j * 16.0), 0, 15))];
        sum += j;
        if (Compositing::jitter(x, y, 8) == j) ++sameAcrossSeeds;
      }
    }
    QVERIFY2(mismatches.none(), mismatches.summary().c_str());
    for (const int count : bins) QVERIFY2(std::abs(count - 4096) < 410, text("bin of %g", count).c_str());
    QVERIFY(std::abs(sum / 65536.0 - 0.5) < 0.01);
    QVERIFY(sameAcrossSeeds < 16);
    // Neighbouring pixels are not correlated along a row.
    double correlation = 0.0;
    for (std::uint32_t x = 0; x + 1 < 4096; ++x) {
      correlation += (Compositing::jitter(x, 3, 7) - 0.5) * (Compositing::jitter(x + 1, 3, 7) - 0.5);
    }
    QVERIFY(std::abs(correlation / 4095.0) < 0.01);  // 1/12 for identical neighbours
  }

  // ----- RayClipper ----------------------------------------------------------------------------

  // The volume box is whole voxels, index -0.5 .. n - 0.5, here with spacing (2, 2, 3) and an
  // offset, so the patient box is x in [9, 29], y in [-6, 34], z in [-0.5, 89.5]; and a sheared
  // (gantry-tilt) volume. The t of each interval is worked out by hand.
  void volumeBoxIntersection() {
    glm::dmat4 indexToPatient(1.0);
    indexToPatient[0] = {2.0, 0.0, 0.0, 0.0};
    indexToPatient[1] = {0.0, 2.0, 0.0, 0.0};
    indexToPatient[2] = {0.0, 0.0, 3.0, 0.0};
    indexToPatient[3] = {10.0, -5.0, 1.0, 1.0};
    const glm::dmat4 toIndex = glm::inverse(indexToPatient);
    const glm::ivec3 dims{10, 20, 30};
    RayInterval i = RayClipper::volumeBox(makeRay({0, 0, 10}, {1, 0, 0}), toIndex, dims);
    QVERIFY2(near(i, 9.0, 29.0), describe(i).c_str());
    i = RayClipper::volumeBox(makeRay({40, 0, 10}, {-1, 0, 0}), toIndex, dims);
    QVERIFY2(near(i, 11.0, 31.0), describe(i).c_str());
    // Diagonal in x-y from (0, -20): x in [9, 29] for t in [9, 29] sqrt 2, y in [-6, 34] for
    // t in [14, 54] sqrt 2.
    i = RayClipper::volumeBox(makeRay({0, -20, 10}, {1, 1, 0}), toIndex, dims);
    QVERIFY2(near(i, 14.0 * kSqrt2, 29.0 * kSqrt2), describe(i).c_str());
    // Parallel to a face, outside it: empty. Pointing away: the interval is behind the origin.
    QVERIFY(RayClipper::volumeBox(makeRay({0, 40, 10}, {1, 0, 0}), toIndex, dims).empty());
    QVERIFY(RayClipper::volumeBox(makeRay({0, 0, 10}, {0, 0, 1}), toIndex, dims).empty());
    i = RayClipper::volumeBox(makeRay({0, 0, 10}, {-1, 0, 0}), toIndex, dims);
    QVERIFY2(near(i, -29.0, -9.0), describe(i).c_str());
    // Sheared: patient = (i, j + k, k), 10^3 voxels. Along +z from (5, 5, -20): k = z needs
    // z in [-0.5, 9.5], j = 5 - z needs z in [-4.5, 5.5]; so t = z + 20 in [19.5, 25.5].
    glm::dmat4 sheared(1.0);
    sheared[2] = {0.0, 1.0, 1.0, 0.0};
    i = RayClipper::volumeBox(makeRay({5, 5, -20}, {0, 0, 1}), glm::inverse(sheared), {10, 10, 10});
    QVERIFY2(near(i, 19.5, 25.5), describe(i).c_str());
  }

  void ballAndBoxRoi() {
    RegionOfInterest roi;
    // Off: the whole ray.
    RayInterval i = RayClipper::roi(makeRay({0, 0, 0}, {1, 0, 0}), roi);
    QVERIFY(i.enter == -kInfinity && i.exit == kInfinity);
    QVERIFY(RayClipper::insideRoi({1e6, 0, 0}, roi));
    // A ball of radius 10 at (5, 0, 0).
    roi = RegionOfInterest{true, RoiShape::Sphere, {5.0, 0.0, 0.0}, glm::dvec3(10.0), glm::dvec3(0.0), false};
    i = RayClipper::roi(makeRay({-20, 0, 0}, {1, 0, 0}), roi);
    QVERIFY2(near(i, 15.0, 35.0), describe(i).c_str());
    i = RayClipper::roi(makeRay({-20, 6, 0}, {1, 0, 0}), roi);  // half-chord sqrt(100 - 36) = 8
    QVERIFY2(near(i, 17.0, 33.0), describe(i).c_str());
    QVERIFY(RayClipper::roi(makeRay({-20, 10.5, 0}, {1, 0, 0}), roi).empty());
    QVERIFY(RayClipper::insideRoi({14.9, 0, 0}, roi));
    QVERIFY(!RayClipper::insideRoi({12.0, 8.0, 0}, roi));  // 7^2 + 8^2 > 10^2
    // An ellipsoid: half-axes (10, 5, 5).
    roi.halfSize = {10.0, 5.0, 5.0};
    i = RayClipper::roi(makeRay({5, -20, 0}, {0, 1, 0}), roi);
    QVERIFY2(near(i, 15.0, 25.0), describe(i).c_str());
    i = RayClipper::roi(makeRay({-20, 0, 0}, {1, 0, 0}), roi);
    QVERIFY2(near(i, 15.0, 35.0), describe(i).c_str());
    // y = 3 on the ellipsoid (x-5)^2/100 + y^2/25 = 1: x - 5 = +-8.
    i = RayClipper::roi(makeRay({-20, 3, 0}, {1, 0, 0}), roi);
    QVERIFY2(near(i, 17.0, 33.0), describe(i).c_str());
    // A box, half-size (10, 20, 30) at the origin.
    roi = RegionOfInterest{true, RoiShape::Box, glm::dvec3(0.0), {10.0, 20.0, 30.0}, glm::dvec3(0.0), false};
    i = RayClipper::roi(makeRay({-50, 0, 0}, {1, 0, 0}), roi);
    QVERIFY2(near(i, 40.0, 60.0), describe(i).c_str());
    i = RayClipper::roi(makeRay({0, -50, 0}, {0, 1, 0}), roi);
    QVERIFY2(near(i, 30.0, 70.0), describe(i).c_str());
    i = RayClipper::roi(makeRay({0, 0, -50}, {0, 0, 1}), roi);
    QVERIFY2(near(i, 20.0, 80.0), describe(i).c_str());
    QVERIFY(RayClipper::roi(makeRay({-50, 21, 0}, {1, 0, 0}), roi).empty());
    QVERIFY(RayClipper::insideRoi({9.9, -19.9, 29.9}, roi));
    QVERIFY(!RayClipper::insideRoi({10.1, 0, 0}, roi));
    // Intervals intersect by the larger entry and the smaller exit.
    const RayInterval both = RayClipper::intersect({1.0, 5.0}, {3.0, 9.0});
    QVERIFY(both.enter == 3.0 && both.exit == 5.0);
    QVERIFY(RayClipper::intersect({1.0, 2.0}, {3.0, 9.0}).empty());
  }

  // The ROI's rotation: about x, then y, then z, all about the patient axes.
  void rotatedRoi() {
    // A bar 20 x 4 x 4 turned 90 degrees about z lies along y.
    RegionOfInterest roi{true, RoiShape::Box, glm::dvec3(0.0), {10.0, 2.0, 2.0}, {0.0, 0.0, 90.0}, false};
    RayInterval i = RayClipper::roi(makeRay({0, -50, 0}, {0, 1, 0}), roi);
    QVERIFY2(near(i, 40.0, 60.0), describe(i).c_str());
    i = RayClipper::roi(makeRay({-50, 0, 0}, {1, 0, 0}), roi);
    QVERIFY2(near(i, 48.0, 52.0), describe(i).c_str());
    // A cube turned 45 degrees about z is a diamond in x-y: a ray along x through the centre
    // enters and leaves at the vertical edges, 10 sqrt 2 from it.
    roi = RegionOfInterest{true, RoiShape::Box, glm::dvec3(0.0), glm::dvec3(10.0), {0.0, 0.0, 45.0}, false};
    i = RayClipper::roi(makeRay({-50, 0, 0}, {1, 0, 0}), roi);
    QVERIFY2(near(i, 50.0 - 10.0 * kSqrt2, 50.0 + 10.0 * kSqrt2), describe(i).c_str());
    QVERIFY(RayClipper::insideRoi({13.0, 0.0, 0.0}, roi));
    QVERIFY(!RayClipper::insideRoi({9.0, 9.0, 0.0}, roi));
    roi.rotationDegrees = glm::dvec3(0.0);
    QVERIFY(!RayClipper::insideRoi({13.0, 0.0, 0.0}, roi));
    QVERIFY(RayClipper::insideRoi({9.0, 9.0, 0.0}, roi));
    // The order: 90 about y takes the bar's x axis to -z, then 90 about z leaves it on z. (Were
    // z applied first, the bar would lie along y.)
    roi = RegionOfInterest{true, RoiShape::Box, glm::dvec3(0.0), {10.0, 1.0, 1.0}, {0.0, 90.0, 90.0}, false};
    i = RayClipper::roi(makeRay({0, 0, -50}, {0, 0, 1}), roi);
    QVERIFY2(near(i, 40.0, 60.0), describe(i).c_str());
    i = RayClipper::roi(makeRay({0, -50, 0}, {0, 1, 0}), roi);
    QVERIFY2(near(i, 49.0, 51.0), describe(i).c_str());
    // And about its own centre: an ellipsoid (10, 5, 5) at (0, 7, 0) turned 90 about z.
    roi = RegionOfInterest{true, RoiShape::Sphere, {0.0, 7.0, 0.0}, {10.0, 5.0, 5.0}, {0.0, 0.0, 90.0}, false};
    i = RayClipper::roi(makeRay({0, -50, 0}, {0, 1, 0}), roi);
    QVERIFY2(near(i, 47.0, 67.0), describe(i).c_str());
    i = RayClipper::roi(makeRay({-50, 7, 0}, {1, 0, 0}), roi);
    QVERIFY2(near(i, 45.0, 55.0), describe(i).c_str());
  }

  // ----- TriangleBvh ---------------------------------------------------------------------------

  // All hits of random rays (many from inside, some along the axes, where the box test divides
  // by zero) against brute force over every triangle of two overlapping spheres and a quad:
  // the same crossings, depths to 1e-9 mm, segments, and normals to 1e-9. Rays within 1e-9 of a
  // triangle edge are skipped (the two formulas may round the inclusive test differently), but
  // must be rare. Undrawn segments and hits outside [tMin, tMax] are left out.
  void bvhFindsEveryHit() {
    const Mesh big = test::sphereMesh({0.0, 0.0, 0.0}, 20.0, 3);
    const Mesh small = test::sphereMesh({10.0, 5.0, 0.0}, 12.0, 2);
    const Mesh quad = test::quadMesh({0.0, 3.0, 0.0}, {25.0, 0.0, 0.0}, {0.0, 4.0, 25.0});
    const std::vector<const Mesh*> meshes{&big, &small, &quad};
    const TriangleBvh bvh(meshes);
    QCOMPARE(bvh.triangleCount(), big.triangleCount() + small.triangleCount() + quad.triangleCount());
    std::mt19937_64 random(5);
    std::uniform_real_distribution<double> coordinate(-40.0, 40.0);
    std::normal_distribution<double> gaussian;
    Mismatches mismatches;
    int skipped = 0, hitting = 0, total = 0;
    for (int r = 0; r < 3000; ++r) {
      const glm::dvec3 origin(coordinate(random), coordinate(random), coordinate(random));
      glm::dvec3 direction(gaussian(random), gaussian(random), gaussian(random));
      if (r % 10 == 0) {  // along an axis
        direction = glm::dvec3(0.0);
        direction[r / 10 % 3] = (r / 30) % 2 == 0 ? 1.0 : -1.0;
      } else if (r % 3 == 0) {  // roughly at the centre, so that most of these hit
        direction = -origin + glm::dvec3(gaussian(random), gaussian(random), gaussian(random)) * 5.0;
      }
      const PixelRay ray = makeRay(origin, direction, 200.0);
      std::vector<bool> drawn{true, r % 4 != 0, true};
      const double tMin = r % 5 == 0 ? 20.0 : 0.0;
      const double tMax = r % 7 == 0 ? 45.0 : ray.farT;
      bool ambiguous = false;
      const std::vector<Crossing> expected = bruteForce(meshes, drawn, ray, tMin, tMax, ambiguous);
      if (ambiguous) {
        ++skipped;
        continue;
      }
      ++total;
      std::vector<RayHit> hits;
      bvh.intersectAll(ray, tMin, tMax, drawn, hits);
      if (!hits.empty()) ++hitting;
      mismatches.require(hits.size() == expected.size(),
                         [&] { return text("ray %g: %g hits, brute force %g", r, static_cast<double>(hits.size()), static_cast<double>(expected.size())); });
      for (std::size_t k = 0; k < std::min(hits.size(), expected.size()); ++k) {
        mismatches.require(std::abs(hits[k].t - expected[k].t) <= 1e-9 && hits[k].segment == expected[k].segment &&
                               maxAbs(hits[k].normal, expected[k].normal) <= 1e-9,
                           [&] { return text("ray %g hit %g: t %.15g, expected %.15g", r, static_cast<double>(k), hits[k].t, expected[k].t); });
        mismatches.require(k == 0 || hits[k - 1].t <= hits[k].t, [&] { return text("ray %g: hits out of order", r); });
      }
    }
    QVERIFY2(mismatches.none(), mismatches.summary().c_str());
    QVERIFY(skipped < 30);
    QVERIFY(hitting > 1000);
    QVERIFY(total > 2900);
  }

  // A ray through an edge shared by two triangles, or a vertex shared by six, is one crossing:
  // the quad's diagonal at several points (perpendicular and oblique rays), the pole vertices
  // of an icosphere (on the y axis, see the reference renderer test), and two coincident quads
  // of two segments, each crossed on its diagonal: one crossing per segment, two in all.
  void sharedEdgeCountsOnce() {
    const Mesh quad = test::quadMesh({0.0, 0.0, 0.0}, {30.0, 0.0, 0.0}, {0.0, 0.0, 30.0});
    const TriangleBvh single({&quad});
    for (const double f : {0.1, 0.25, 0.5, 0.77}) {
      const glm::dvec3 onDiagonal = glm::dvec3(-30.0, 0.0, -30.0) + f * glm::dvec3(60.0, 0.0, 60.0);
      for (const glm::dvec3& from : {glm::dvec3(0, -100, 0), glm::dvec3(13, -100, -7), glm::dvec3(-40, 80, 25)}) {
        const glm::dvec3 origin = onDiagonal + from;
        std::vector<RayHit> hits;
        single.intersectAll(makeRay(origin, onDiagonal - origin), 0.0, 1000.0, {true}, hits);
        QVERIFY2(hits.size() == 1, text("%g hits on the diagonal at %g", static_cast<double>(hits.size()), f).c_str());
      }
    }
    const Mesh sphere = test::sphereMesh({0.0, 0.0, 0.0}, 12.0, 3);
    const TriangleBvh ball({&sphere});
    std::vector<RayHit> hits;
    ball.intersectAll(makeRay({0, -100, 0}, {0, 1, 0}), 0.0, 1000.0, {true}, hits);
    QCOMPARE(hits.size(), std::size_t{2});
    QVERIFY(std::abs(hits[0].t - 88.0) < 1e-9 && std::abs(hits[1].t - 112.0) < 1e-9);
    // Through the midpoint of each edge of the first 20 triangles, from outside along the radius.
    for (std::size_t t = 0; t < 60; t += 3) {
      for (int e = 0; e < 3; ++e) {
        const glm::dvec3 a(sphere.positions[sphere.indices[t + static_cast<std::size_t>(e)]]);
        const glm::dvec3 b(sphere.positions[sphere.indices[t + static_cast<std::size_t>((e + 1) % 3)]]);
        const glm::dvec3 midpoint = 0.5 * (a + b);
        hits.clear();
        ball.intersectAll(makeRay(midpoint * 5.0, -midpoint), 0.0, 1000.0, {true}, hits);
        QVERIFY2(hits.size() == 2, text("%g hits through an edge midpoint", static_cast<double>(hits.size())).c_str());
      }
    }
    // Two segments with the same tilted quad: along its diagonal every ray meets both triangles
    // of both segments at (nearly) one depth; each segment must count once.
    const Mesh tilted = test::quadMesh({1.3, 2.1, -0.7}, {30.0, 5.0, 3.0}, {-2.0, 4.0, 28.0});
    const TriangleBvh coincident({&tilted, &tilted});
    const glm::dvec3 corner0(tilted.positions[0]);
    const glm::dvec3 corner2(tilted.positions[2]);
    std::mt19937_64 random(6);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Mismatches mismatches;
    for (int r = 0; r < 500; ++r) {
      const glm::dvec3 onDiagonal = corner0 + unit(random) * (corner2 - corner0);
      const glm::dvec3 origin = onDiagonal + glm::dvec3(40.0 * unit(random) - 20.0, -100.0, 40.0 * unit(random) - 20.0);
      hits.clear();
      coincident.intersectAll(makeRay(origin, onDiagonal - origin), 0.0, 1000.0, {true, true}, hits);
      const bool ok = hits.size() == 2 && hits[0].segment != hits[1].segment;
      mismatches.require(ok, [&] { return text("%g hits on the coincident diagonal (ray %g)", static_cast<double>(hits.size()), r); });
    }
    QVERIFY2(mismatches.none(), mismatches.summary().c_str());
  }
};

QTEST_GUILESS_MAIN(ShaderMathTest)
#include "ShaderMathTest.moc"
