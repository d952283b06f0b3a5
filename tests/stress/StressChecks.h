#pragma once
// What every stress case checks besides its own closed form: the GL image against the CPU
// reference at the GPU's sampling (the render tests' tolerance, below), frame statistics that
// make sense, a reference image that is finite and in range (no NaN or Inf reached the colour),
// and a second frame that is bit-identical to the first (no flicker, nothing uninitialised).
// A failing image comparison keeps the GL image, the expected one and a difference image under
// <build>/test-output/ (GlRenderHarness::compareAndKeep).
#include <QtTest>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "GlRenderHarness.h"

// In initTestCase: makes the harness, or skips the whole suite on a machine without GL 4.5.
#define DIAPHANE_START_GL_HARNESS(harness)                                                 \
  do {                                                                                     \
    (harness) = std::make_unique<diaphane::test::GlRenderHarness>();                       \
    if (!(harness)->isValid()) QSKIP(("no usable GL 4.5: " + (harness)->error()).c_str()); \
  } while (false)

namespace diaphane::test::stress {

// The render tests' tolerance (HybridRendererAccuracyGLTest, docs/design.md, "implementation"): at
// the same sampling as the reference, max |error| <= 2 LSB and >= 99.9 % of the pixels with every
// channel within 1 LSB; what is left is float32 vs double and the odd pixel centre on an edge.
constexpr int kMaxAbs = 2;
constexpr double kWithin1 = 0.999;

inline std::string statisticsProblems(const render::FrameStatistics& s) {
  std::string problems;
  const auto fail = [&problems](const std::string& problem) { problems += problem + "; "; };
  if (s.glErrors != 0) fail(std::to_string(s.glErrors) + " GL errors");
  if (!std::isfinite(s.meanListLength) || s.meanListLength < 0.0 ||
      s.meanListLength > static_cast<double>(s.maxListLength) ||
      (s.maxListLength > 0 && s.meanListLength < 1.0)) {
    fail("mean list length " + std::to_string(s.meanListLength) + " with max " +
         std::to_string(s.maxListLength));
  }
  for (const double ms : {s.depthPassMs, s.listPassMs, s.resolvePassMs, s.totalGpuMs}) {
    if (!std::isfinite(ms) || ms < 0.0) fail("pass time " + std::to_string(ms) + " ms");
  }
  if (s.attempts == 0 && (s.fragments != 0 || s.maxListLength != 0))
    fail("fragments without a list pass");
  if (s.attempts > 0 && s.fragments > s.nodeCapacity) {
    fail(std::to_string(s.fragments) + " fragments stored in a capacity of " +
         std::to_string(s.nodeCapacity));
  }
  if (s.fragments > s.fragmentsNeeded) fail("more fragments stored than counted");
  if (!s.fallbackActive && s.fragments != s.fragmentsNeeded) {
    fail(std::to_string(s.fragmentsNeeded - s.fragments) + " fragments lost without the fallback");
  }
  if (s.fallbackActive == s.omittedSegments.empty())
    fail("fallback flag and omitted segments disagree");
  if (s.pixelsPastLayerLimit != 0)
    fail(std::to_string(s.pixelsPastLayerLimit) + " pixels past the layer limit");
  return problems;
}

inline std::string referenceProblems(const reference::ReferenceImage& image) {
  for (const glm::dvec3& colour : image.color) {
    for (int channel = 0; channel < 3; ++channel) {
      const double value = colour[channel];
      if (!std::isfinite(value) || value < -1e-9 || value > 1.0 + 1e-9) {
        return "reference colour " + std::to_string(value) + " is not finite in [0, 1]; ";
      }
    }
  }
  return {};
}

inline std::string repeatProblems(const GlFrame& first, const GlFrame& again) {
  std::size_t differing = 0;
  for (std::size_t i = 0; i < first.rgba.size() && i < again.rgba.size(); ++i) {
    differing += first.rgba[i] != again.rgba[i] ? 1U : 0U;
  }
  if (differing == 0 && first.rgba.size() == again.rgba.size()) return {};
  return "a second identical frame differs in " + std::to_string(differing) + " bytes; ";
}

// The pixel with the largest error, for the failure message: "(x, y from the bottom) GL r g b,
// expected r g b".
inline std::string worstPixel(glm::ivec2 size, const std::vector<std::uint8_t>& actual,
                              const std::vector<std::uint8_t>& expected) {
  int worst = -1;
  std::size_t where = 0;
  for (std::size_t i = 0; i + 3 < actual.size() && i + 3 < expected.size(); i += 4) {
    for (std::size_t channel = 0; channel < 3; ++channel) {
      const int error = std::abs(int{actual[i + channel]} - int{expected[i + channel]});
      if (error > worst) {
        worst = error;
        where = i;
      }
    }
  }
  const auto pixel = static_cast<int>(where / 4);
  const auto rgb = [&where](const std::vector<std::uint8_t>& image) {
    return std::to_string(image[where]) + " " + std::to_string(image[where + 1]) + " " +
           std::to_string(image[where + 2]);
  };
  return "worst pixel (" + std::to_string(pixel % size.x) + ", " +
         std::to_string(size.y - 1 - pixel / size.x) + ") GL " + rgb(actual) + ", expected " +
         rgb(expected);
}

struct Outcome {
  GlFrame frame;
  reference::ReferenceImage reference;
  std::vector<std::uint8_t> expected;  // the reference as RGBA8, top-down
  reference::ImageDifference difference;
  std::string summary;
  std::string imageProblems;  // GL vs reference
  std::string otherProblems;  // statistics, finiteness, repeatability
  std::string problems;       // both; empty when every check passed
};

// The GL frame against the reference at the GPU's sampling, with the shared sanity checks.
inline Outcome checkAgainstReference(GlRenderHarness& harness, const std::string& name,
                                     const VisualState& state, const glm::dmat4& view,
                                     const glm::dmat4& projection, glm::ivec2 size,
                                     const render::RendererSettings& settings = {},
                                     int maxAbs = kMaxAbs, double within1 = kWithin1) {
  Outcome outcome;
  outcome.frame = harness.render(state, view, projection, size, settings);
  outcome.reference = harness.referenceAtGpuSampling(state, view, projection, size, settings);
  outcome.expected = outcome.reference.toRgba8TopDown();
  bool passed = false;
  outcome.difference =
      compareAndKeep(name, outcome.frame, outcome.expected, passed, maxAbs, within1);
  outcome.summary = name + ": " + outcome.difference.summary();
  if (!passed) {
    outcome.imageProblems = outcome.summary + ": GL vs reference beyond tolerance, " +
                            worstPixel(size, outcome.frame.rgba, outcome.expected) + "; ";
  }
  std::string other = statisticsProblems(outcome.frame.statistics);
  other += referenceProblems(outcome.reference);
  const GlFrame again = harness.render(state, view, projection, size, settings);
  other += repeatProblems(outcome.frame, again);
  other += statisticsProblems(again.statistics);
  if (!other.empty()) outcome.otherProblems = name + ": " + other;
  outcome.problems = outcome.imageProblems + outcome.otherProblems;
  return outcome;
}

inline Outcome checkAgainstReference(GlRenderHarness& harness, const std::string& name,
                                     const Case& scene, const VisualState& state,
                                     const Camera& camera, glm::ivec2 size,
                                     const render::RendererSettings& settings = {},
                                     int maxAbs = kMaxAbs, double within1 = kWithin1) {
  return checkAgainstReference(harness, name, state, camera.view(),
                               GlRenderHarness::projectionFor(camera, size, scene), size, settings,
                               maxAbs, within1);
}

// A closed-form image: `expected` is RGBA8 top-down; pixels where `skip` is set (a ray that
// grazes an edge, whose answer depends on float vs double) take the GL value.
inline std::string closedFormProblems(const std::string& name, const GlFrame& frame,
                                      std::vector<std::uint8_t> expected,
                                      const std::vector<bool>& skip, int maxAbs, double within1) {
  for (std::size_t pixel = 0; pixel < skip.size(); ++pixel) {
    if (!skip[pixel]) continue;
    for (std::size_t channel = 0; channel < 4; ++channel)
      expected[4 * pixel + channel] = frame.rgba[4 * pixel + channel];
  }
  bool passed = false;
  const auto difference = compareAndKeep(name, frame, expected, passed, maxAbs, within1);
  return passed ? std::string()
                : name + " vs closed form: " + difference.summary() + ", " +
                      worstPixel(frame.size, frame.rgba, expected);
}

// Pixel (x, y) counted from the bottom left, as the reference counts it, in a top-down frame.
inline std::size_t topDownOffset(glm::ivec2 size, int x, int yFromBottom) {
  return 4 * static_cast<std::size_t>(x + size.x * (size.y - 1 - yFromBottom));
}

}  // namespace diaphane::test::stress
