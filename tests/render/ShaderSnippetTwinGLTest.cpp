// Each numeric GLSL snippet against its CPU twin in core/reference, function by function: the
// snippet's functions run in a compute shader over a table of inputs, and each output is
// compared with what the twin computes for the same input. A drift between the two shows here
// as the function and the input that differ, rather than as a whole-frame difference.
//
// The shader computes in float32 and the twin in double, so continuous results may differ by
// float rounding: at most kFloatTolerance on values in [0, 1], about 1/4000 of an 8-bit step.
// Decisions (early stop, inside the ROI) must agree exactly except for inputs within float
// rounding of the decision's boundary, which the tables avoid or the checks name.
#include <QtTest>
#include <bit>
#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "LargestDifference.h"
#include "SyntheticScenes.h"
#include "TestGlContext.h"
#include "reference/ClassificationLut.h"
#include "reference/Compositing.h"
#include "reference/HeatColorScale.h"
#include "reference/PreintegrationTable.h"
#include "reference/RayClipper.h"
#include "reference/SurfaceShading.h"
#include "render/GlObject.h"
#include "render/OffscreenGlContext.h"
#include "render/ShaderBindings.h"
#include "render/ShaderProgram.h"

using namespace diaphane;
using reference::Compositing;

namespace {

constexpr double kFloatTolerance = 1e-6;
constexpr GLuint kGroupSize = 64;

float asFloat(std::uint32_t bits) { return std::bit_cast<float>(bits); }

// One compute program: `body` reads the case's inputs with arg(k) and writes its outputs with
// put(k, value), all vec4.
std::string kernel(const std::string& includes, const std::string& body) {
  return includes + R"glsl(
layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Inputs { vec4 inputs[]; };
layout(std430, binding = 1) writeonly buffer Outputs { vec4 outputs[]; };
uniform uint uCases;
uniform uint uInputsPerCase;
uniform uint uOutputsPerCase;
uint caseIndex;
vec4 arg(uint k) { return inputs[caseIndex * uInputsPerCase + k]; }
void put(uint k, vec4 value) { outputs[caseIndex * uOutputsPerCase + k] = value; }
void main() {
  caseIndex = gl_GlobalInvocationID.x;
  if (caseIndex >= uCases) return;
)glsl" + body +
         "\n}\n";
}

std::mt19937& generator() {
  static std::mt19937 generator(20261221U);
  return generator;
}

double uniform(double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(generator());
}

glm::vec4 randomPremultiplied() {
  const double alpha = uniform(0.0, 1.0);
  return glm::vec4(glm::dvec3(uniform(0.0, 1.0), uniform(0.0, 1.0), uniform(0.0, 1.0)) * alpha,
                   alpha);
}

glm::vec3 randomDirection() {
  glm::dvec3 direction(uniform(-1.0, 1.0), uniform(-1.0, 1.0), uniform(-1.0, 1.0));
  while (glm::length(direction) < 1e-3)
    direction = glm::dvec3(uniform(-1.0, 1.0), uniform(-1.0, 1.0), 1.0);
  return glm::vec3(glm::normalize(direction));
}

std::string describe(const glm::dvec4& value) {
  return QString("(%1, %2, %3, %4)")
      .arg(value.x, 0, 'g', 9)
      .arg(value.y, 0, 'g', 9)
      .arg(value.z, 0, 'g', 9)
      .arg(value.w, 0, 'g', 9)
      .toStdString();
}

}  // namespace

class ShaderSnippetTwinGLTest : public QObject {
  Q_OBJECT

  std::unique_ptr<render::OffscreenGlContext> context_;
  QOpenGLFunctions_4_5_Core* gl_ = nullptr;

  // Runs `program` over `inputs` (inputsPerCase vec4 a case) and returns outputsPerCase vec4 a
  // case.
  std::vector<glm::vec4> run(render::ShaderProgram& program, const std::vector<glm::vec4>& inputs,
                             GLuint inputsPerCase, GLuint outputsPerCase) {
    const auto cases = static_cast<GLuint>(inputs.size() / inputsPerCase);
    const render::GlBuffer in = render::GlBuffer::create(*gl_);
    const render::GlBuffer out = render::GlBuffer::create(*gl_);
    gl_->glNamedBufferData(in.id(), static_cast<GLsizei>(inputs.size() * sizeof(glm::vec4)),
                           inputs.data(), GL_STATIC_DRAW);
    std::vector<glm::vec4> outputs(static_cast<std::size_t>(cases) * outputsPerCase,
                                   glm::vec4(-7.0F));
    gl_->glNamedBufferData(out.id(), static_cast<GLsizei>(outputs.size() * sizeof(glm::vec4)),
                           outputs.data(), GL_DYNAMIC_COPY);
    gl_->glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, in.id());
    gl_->glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, out.id());
    program.set("uCases", cases);
    program.set("uInputsPerCase", inputsPerCase);
    program.set("uOutputsPerCase", outputsPerCase);
    program.use();
    gl_->glDispatchCompute((cases + kGroupSize - 1) / kGroupSize, 1, 1);
    gl_->glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
    gl_->glGetNamedBufferSubData(
        out.id(), 0, static_cast<GLsizei>(outputs.size() * sizeof(glm::vec4)), outputs.data());
    gl_->glUseProgram(0);
    return outputs;
  }

  std::vector<glm::vec4> run(const std::string& includes, const std::string& body,
                             const std::vector<glm::vec4>& inputs, GLuint inputsPerCase,
                             GLuint outputsPerCase,
                             const std::function<void(render::ShaderProgram&)>& uniforms = {}) {
    render::ShaderProgram program(*gl_, render::ShaderProgram::ComputeText{kernel(includes, body)});
    if (uniforms) uniforms(program);
    return run(program, inputs, inputsPerCase, outputsPerCase);
  }

  // The classification texture as ClassificationTable makes it.
  render::GlTexture uploadLut(const reference::ClassificationLut& lut) {
    render::GlTexture texture = render::GlTexture::create(*gl_, GL_TEXTURE_1D);
    gl_->glTextureStorage1D(texture.id(), 1, GL_RGBA32F, lut.entryCount());
    gl_->glTextureSubImage1D(texture.id(), 0, 0, lut.entryCount(), GL_RGBA, GL_FLOAT,
                             lut.entries().data());
    return texture;
  }

  void setLutUniforms(render::ShaderProgram& program, const reference::ClassificationLut& lut) {
    program.set("uLutFirstHu", static_cast<float>(lut.firstHu()));
    program.set("uLutSpacingHu", static_cast<float>(lut.spacingHu()));
    program.set("uLutEntries", lut.entryCount());
    program.set("uLutClamps", lut.purpose() == reference::LutPurpose::MaximumIntensity);
    program.set("uUnitDistanceMm", static_cast<float>(lut.unitDistanceMm()));
  }

 private slots:
  void initTestCase() {
    const std::string missing = test::openTestGlContext(context_, gl_);
    if (!missing.empty()) QSKIP(missing.c_str());
  }

  // compositing.glsl correctOpacity, over lengths from a hundredth of the unit to a hundred
  // units, alphas from 0 through 1 (both ends are special cases).
  void opacityCorrectionMatchesItsTwin() {
    std::vector<glm::vec4> inputs;
    for (int i = 0; i < 4000; ++i) {
      glm::vec4 sample = randomPremultiplied();
      if (i % 97 == 0) sample = glm::vec4(0.0F);
      if (i % 89 == 0) sample = glm::vec4(0.3F, 0.2F, 0.1F, 1.0F);
      const double length = std::pow(10.0, uniform(-2.0, 2.0));
      inputs.push_back(sample);
      inputs.emplace_back(length, uniform(0.1, 4.0), 0.0F, 0.0F);
    }
    const auto outputs =
        run("#include \"compositing.glsl\"\n",
            "vec4 p = arg(1u); put(0u, correctOpacity(arg(0u), p.x, p.y));", inputs, 2, 1);
    for (std::size_t i = 0; i < outputs.size(); ++i) {
      const glm::dvec4 sample(inputs[2 * i]);
      const glm::dvec4 parameters(inputs[2 * i + 1]);
      const glm::dvec4 expected = Compositing::correctOpacity(sample, parameters.x, parameters.y);
      const double difference = test::largestDifference(glm::dvec4(outputs[i]), expected);
      QVERIFY2(
          difference <= 4.0 * kFloatTolerance,
          qPrintable(QString::fromStdString(
              "correctOpacity" + describe(sample) + ", length " + std::to_string(parameters.x) +
              ": GPU " + describe(glm::dvec4(outputs[i])) + ", CPU " + describe(expected))));
    }
  }

  // compositing.glsl over, applied in sequence as the march does: eight layers front to back.
  void overMatchesItsTwin() {
    constexpr int kLayers = 8;
    std::vector<glm::vec4> inputs;
    for (int i = 0; i < 1000 * kLayers; ++i) inputs.push_back(randomPremultiplied());
    const auto outputs =
        run("#include \"compositing.glsl\"\n",
            "vec4 a = vec4(0.0); for (uint k = 0u; k < 8u; ++k) { over(a, arg(k)); "
            "put(k, a); }",
            inputs, kLayers, kLayers);
    for (std::size_t c = 0; c < inputs.size() / kLayers; ++c) {
      glm::dvec4 accumulated(0.0);
      for (int k = 0; k < kLayers; ++k) {
        Compositing::over(accumulated,
                          glm::dvec4(inputs[c * kLayers + static_cast<std::size_t>(k)]));
        const glm::dvec4 gpu(outputs[c * kLayers + static_cast<std::size_t>(k)]);
        QVERIFY2(
            test::largestDifference(gpu, accumulated) <= kFloatTolerance,
            qPrintable(QString::fromStdString("over, layer " + std::to_string(k) + ": GPU " +
                                              describe(gpu) + ", CPU " + describe(accumulated))));
      }
    }
  }

  // compositing.glsl toByte and restCannotChange8Bit: the early stop must decide as the twin
  // does. Inputs near the end of a march (A close to 1) make both answers common.
  void earlyStopMatchesItsTwin() {
    std::vector<glm::vec4> inputs;
    for (int i = 0; i < 20000; ++i) {
      const double alpha = 1.0 - std::pow(10.0, uniform(-5.0, 0.0));
      inputs.emplace_back(glm::dvec3(uniform(0.0, alpha), uniform(0.0, alpha), uniform(0.0, alpha)),
                          alpha);
    }
    const auto outputs = run("#include \"compositing.glsl\"\n",
                             "vec4 a = arg(0u); put(0u, vec4(restCannotChange8Bit(a) ? 1.0 : 0.0, "
                             "toByte(a.r), toByte(a.g), toByte(a.b)));",
                             inputs, 1, 1);
    int stops = 0;
    for (std::size_t i = 0; i < outputs.size(); ++i) {
      const glm::dvec4 accumulated(inputs[i]);
      // Within float rounding of a byte's rounding boundary the float and double answers may
      // differ; such inputs say nothing about a drift.
      const auto nearBoundary = [](double value) {
        const double scaled = std::clamp(value, 0.0, 1.0) * 255.0;
        return std::abs(scaled - std::floor(scaled) - 0.5) < 1e-4;
      };
      const double rest = 1.0 - accumulated.a;
      bool ambiguous = false;
      for (int channel = 0; channel < 3; ++channel) {
        ambiguous = ambiguous || nearBoundary(accumulated[channel]) ||
                    nearBoundary(accumulated[channel] + rest);
        if (!nearBoundary(accumulated[channel])) {
          QCOMPARE(static_cast<int>(outputs[i][channel + 1]),
                   static_cast<int>(Compositing::toByte(accumulated[channel])));
        }
      }
      if (ambiguous) continue;
      const bool expected = Compositing::restCannotChange8Bit(accumulated);
      stops += expected ? 1 : 0;
      QVERIFY2((outputs[i].x == 1.0F) == expected,
               qPrintable(QString::fromStdString("restCannotChange8Bit" + describe(accumulated))));
    }
    QVERIFY2(stops > 1000 && stops < 19000, "the table must hold both answers");
  }

  // compositing.glsl jitterOffset (and pcgHash): bit for bit, it is integer arithmetic and a
  // 24-bit fraction.
  void jitterHashMatchesItsTwin() {
    std::vector<glm::vec4> inputs;
    std::uniform_int_distribution<std::uint32_t> anyWord;
    for (int i = 0; i < 5000; ++i) {
      const std::uint32_t x =
          i < 2500 ? static_cast<std::uint32_t>(i % 64) : anyWord(generator()) % 8192U;
      const std::uint32_t y =
          i < 2500 ? static_cast<std::uint32_t>(i / 64) : anyWord(generator()) % 8192U;
      const std::uint32_t seed = i % 3 == 0 ? 0U : anyWord(generator());
      inputs.emplace_back(asFloat(x), asFloat(y), asFloat(seed), 0.0F);
    }
    const auto outputs =
        run("#include \"compositing.glsl\"\n",
            "uvec4 p = floatBitsToUint(arg(0u)); put(0u, vec4(jitterOffset(p.x, p.y, p.z)));",
            inputs, 1, 1);
    for (std::size_t i = 0; i < outputs.size(); ++i) {
      const auto bits = [&](int k) { return std::bit_cast<std::uint32_t>(inputs[i][k]); };
      const double expected = Compositing::jitter(bits(0), bits(1), bits(2));
      QVERIFY2(static_cast<double>(outputs[i].x) == expected,
               qPrintable(QString("jitterOffset(%1, %2, %3): GPU %4, CPU %5")
                              .arg(bits(0))
                              .arg(bits(1))
                              .arg(bits(2))
                              .arg(outputs[i].x, 0, 'g', 9)
                              .arg(expected, 0, 'g', 9)));
    }
  }

  // roi.glsl insideRoi and intersectRoi against RayClipper, for boxes and ellipsoids with their
  // own rotation, enabled and not.
  void roiTestsMatchTheirTwin_data() {
    QTest::addColumn<int>("shape");
    QTest::addColumn<bool>("enabled");
    QTest::newRow("box") << static_cast<int>(RoiShape::Box) << true;
    QTest::newRow("ellipsoid") << static_cast<int>(RoiShape::Sphere) << true;
    QTest::newRow("disabled") << static_cast<int>(RoiShape::Box) << false;
  }
  void roiTestsMatchTheirTwin() {
    QFETCH(int, shape);
    QFETCH(bool, enabled);
    RegionOfInterest roi;
    roi.enabled = enabled;
    roi.shape = static_cast<RoiShape>(shape);
    roi.center = glm::dvec3(12.0, -7.0, 30.0);
    roi.halfSize = glm::dvec3(40.0, 25.0, 60.0);
    roi.rotationDegrees = glm::dvec3(20.0, -35.0, 50.0);
    std::vector<glm::vec4> inputs;
    for (int i = 0; i < 4000; ++i) {
      const glm::dvec3 point =
          roi.center + glm::dvec3(uniform(-90.0, 90.0), uniform(-90.0, 90.0), uniform(-90.0, 90.0));
      inputs.emplace_back(glm::vec3(point), 0.0F);
      inputs.emplace_back(randomDirection(), 0.0F);
    }
    const auto setRoi = [&](render::ShaderProgram& program) {
      program.set("uRoiEnabled", roi.enabled);
      program.set("uRoiIsSphere", roi.shape == RoiShape::Sphere);
      program.set("uPatientToRoi", glm::mat4(roi.patientToUnit()));
    };
    const auto outputs =
        run("#include \"roi.glsl\"\n",
            "Ray ray; ray.origin = arg(0u).xyz; ray.direction = arg(1u).xyz; ray.farT = 1e30;\n"
            "put(0u, vec4(insideRoi(ray.origin) ? 1.0 : 0.0, intersectRoi(ray), 0.0));",
            inputs, 2, 1, setRoi);
    const glm::dmat4 toUnit = roi.patientToUnit();
    int inside = 0;
    for (std::size_t i = 0; i < outputs.size(); ++i) {
      const glm::dvec3 point(inputs[2 * i]);
      // The direction exactly as the shader reads it, not normalised again in double.
      reference::PixelRay ray;
      ray.origin = point;
      ray.direction = glm::dvec3(inputs[2 * i + 1]);
      ray.farT = 1e30;
      const glm::dvec3 unit(toUnit * glm::dvec4(point, 1.0));
      const double boundary =
          roi.shape == RoiShape::Sphere
              ? std::abs(glm::length(unit) - 1.0)
              : std::abs(std::max({std::abs(unit.x), std::abs(unit.y), std::abs(unit.z)}) - 1.0);
      const bool expectedInside = reference::RayClipper::insideRoi(point, roi);
      inside += expectedInside ? 1 : 0;
      if (!enabled || boundary > 1e-5) {
        QVERIFY2(
            (outputs[i].x == 1.0F) == expectedInside,
            qPrintable(QString::fromStdString("insideRoi" + describe(glm::dvec4(point, 0.0)))));
      }
      const reference::RayInterval expected = reference::RayClipper::roi(ray, roi);
      if (!enabled) {
        QVERIFY(outputs[i].y <= -1e29F && outputs[i].z >= 1e29F);
        continue;
      }
      const bool gpuEmpty = !(outputs[i].z > outputs[i].y);
      // A ray that grazes the region (a chord of less than a micrometre) may be empty on one side.
      if (expected.exit - expected.enter < 1e-3) continue;
      QVERIFY2(!gpuEmpty, qPrintable(QString::fromStdString("intersectRoi misses" +
                                                            describe(glm::dvec4(point, 0.0)))));
      // Float rounding of |origin|^2 - 1 in the unit frame moves the roots of a grazing ray by
      // about that error over the chord: the intersection is ill-conditioned there on any GPU.
      const double largestHalf = std::max({roi.halfSize.x, roi.halfSize.y, roi.halfSize.z});
      const double grazing = 2.4e-7 * glm::dot(unit, unit) * largestHalf * largestHalf /
                             std::max(expected.exit - expected.enter, 1e-3);
      const double scale =
          1e-6 * (std::abs(expected.enter) + std::abs(expected.exit) + 100.0) + grazing;
      QVERIFY2(std::abs(static_cast<double>(outputs[i].y) - expected.enter) <= scale &&
                   std::abs(static_cast<double>(outputs[i].z) - expected.exit) <= scale,
               qPrintable(QString("intersectRoi: GPU [%1, %2], CPU [%3, %4]")
                              .arg(outputs[i].y)
                              .arg(outputs[i].z)
                              .arg(expected.enter)
                              .arg(expected.exit)));
    }
    if (enabled)
      QVERIFY2(inside > 100 && inside < 3900, "the table must hold points inside and outside");
  }

  // shading.glsl shadeSurface and shadePremultiplied against SurfaceShading, every angle
  // including grazing ones and a zero normal.
  void shadingMatchesItsTwin() {
    std::vector<glm::vec4> inputs;
    for (int i = 0; i < 4000; ++i) {
      const glm::vec3 normal = i % 101 == 0
                                   ? glm::vec3(0.0F)
                                   : randomDirection() * static_cast<float>(uniform(0.1, 3.0));
      inputs.emplace_back(glm::dvec3(uniform(0.0, 1.0), uniform(0.0, 1.0), uniform(0.0, 1.0)),
                          uniform(0.0, 1.0));
      inputs.emplace_back(normal, 0.0F);
      inputs.emplace_back(randomDirection(), 0.0F);
      inputs.push_back(randomPremultiplied());
    }
    const auto outputs = run("#include \"shading.glsl\"\n",
                             "vec4 c = arg(0u); vec3 n = arg(1u).xyz; vec3 e = arg(2u).xyz;\n"
                             "put(0u, shadeSurface(c.rgb, c.a, n, e));\n"
                             "put(1u, shadePremultiplied(arg(3u), n, e));",
                             inputs, 4, 2);
    for (std::size_t i = 0; i < outputs.size() / 2; ++i) {
      const glm::dvec4 surface(inputs[4 * i]);
      const glm::dvec3 normal(inputs[4 * i + 1]);
      const glm::dvec3 toEye(inputs[4 * i + 2]);
      const glm::dvec4 sample(inputs[4 * i + 3]);
      const glm::dvec4 expectedSurface =
          reference::SurfaceShading::shadeSurface(glm::dvec3(surface), surface.a, normal, toEye);
      const glm::dvec4 expectedSample =
          reference::SurfaceShading::shadePremultiplied(sample, normal, toEye);
      // pow(cosine, 24) near a grazing angle is the least exact step in float.
      QVERIFY2(test::largestDifference(glm::dvec4(outputs[2 * i]), expectedSurface) <=
                   8.0 * kFloatTolerance,
               qPrintable(QString::fromStdString("shadeSurface: GPU " +
                                                 describe(glm::dvec4(outputs[2 * i])) + ", CPU " +
                                                 describe(expectedSurface))));
      QVERIFY2(test::largestDifference(glm::dvec4(outputs[2 * i + 1]), expectedSample) <=
                   8.0 * kFloatTolerance,
               qPrintable(QString::fromStdString("shadePremultiplied: GPU " +
                                                 describe(glm::dvec4(outputs[2 * i + 1])) +
                                                 ", CPU " + describe(expectedSample))));
    }
  }

  // heat.glsl heatColor against HeatColorScale, every count up to the maximum for small maxima
  // and spread ones for large.
  void heatColoursMatchTheirTwin() {
    std::vector<glm::vec4> inputs;
    for (const std::uint32_t maximum : {0U, 1U, 2U, 3U, 5U, 14U, 64U, 4097U, 1000000U}) {
      for (std::uint32_t count = 0; count <= std::min(maximum + 1U, 300U); ++count) {
        inputs.emplace_back(asFloat(count), asFloat(maximum), 0.0F, 0.0F);
      }
      inputs.emplace_back(asFloat(maximum), asFloat(maximum), 0.0F, 0.0F);
      inputs.emplace_back(asFloat(maximum / 3U), asFloat(maximum), 0.0F, 0.0F);
    }
    const auto outputs =
        run("#include \"heat.glsl\"\n",
            "uvec4 p = floatBitsToUint(arg(0u)); put(0u, vec4(heatColor(p.x, p.y), 0.0));", inputs,
            1, 1);
    for (std::size_t i = 0; i < outputs.size(); ++i) {
      const auto count = std::bit_cast<std::uint32_t>(inputs[i].x);
      const auto maximum = std::bit_cast<std::uint32_t>(inputs[i].y);
      const glm::dvec4 expected(reference::HeatColorScale::color(count, maximum), 0.0);
      QVERIFY2(test::largestDifference(glm::dvec4(outputs[i]), expected) <= kFloatTolerance,
               qPrintable(QString("heatColor(%1, %2)").arg(count).arg(maximum)));
    }
  }

  // classification.glsl classify against ClassificationLut::sample, inside the window and
  // outside it, for compositing (transparent outside) and maximum intensity (clamped).
  void classificationMatchesItsTwin_data() {
    QTest::addColumn<bool>("maximumIntensity");
    QTest::newRow("compositing") << false;
    QTest::newRow("maximum intensity") << true;
  }
  void classificationMatchesItsTwin() {
    QFETCH(bool, maximumIntensity);
    const VisualState state =
        test::stateWithTransferFunction({100.0, 1200.0}, {{-300.0, {0.2F, 0.3F, 0.9F, 0.0F}},
                                                          {-100.0, {0.9F, 0.4F, 0.3F, 0.15F}},
                                                          {206.0, {1.0F, 1.0F, 1.0F, 0.9F}},
                                                          {600.0, {1.0F, 1.0F, 1.0F, 1.0F}}});
    const reference::ClassificationLut lut(state, maximumIntensity
                                                      ? reference::LutPurpose::MaximumIntensity
                                                      : reference::LutPurpose::Compositing);
    const render::GlTexture texture = uploadLut(lut);
    gl_->glBindTextureUnit(render::ShaderBindings::kClassificationTexture, texture.id());
    std::vector<glm::vec4> inputs;
    for (int i = 0; i < 4000; ++i) inputs.emplace_back(uniform(-700.0, 900.0), 0.0F, 0.0F, 0.0F);
    const auto outputs =
        run("#include \"classification.glsl\"\n", "put(0u, classify(arg(0u).x));", inputs, 1, 1,
            [&](render::ShaderProgram& program) { setLutUniforms(program, lut); });
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      const glm::dvec4 expected = lut.sample(inputs[i].x);
      const double difference = test::largestDifference(glm::dvec4(outputs[i]), expected);
      const std::string message = "classify at " + std::to_string(inputs[i].x) + " HU: GPU " +
                                  describe(glm::dvec4(outputs[i])) + ", CPU " + describe(expected);
      QVERIFY2(difference <= 2e-6, message.c_str());
    }
  }

  // preintegration.glsl preintegratedEntry and preintegratedPiece against PreintegrationTable:
  // the same float tables uploaded as the renderer does, pieces across and beyond the window,
  // of every length up to two steps, many of them exactly one step. Float HU positions (about
  // 3e-5 HU at 500 HU) move the bilinear weights, so the bound is 2e-5, 1/200 of an 8-bit step.
  void preintegrationMatchesItsTwin() {
    VisualState state;
    state.windowing = {100.0, 1200.0};
    state.transferFunction.enabled = true;
    state.transferFunction.points = {
        {-300.0, {0.2F, 0.3F, 0.9F, 0.0F}}, {-100.0, {0.9F, 0.4F, 0.3F, 0.15F}},
        {200.0, {0.9F, 0.8F, 0.3F, 0.0F}},  {206.0, {1.0F, 1.0F, 1.0F, 0.9F}},
        {212.0, {1.0F, 1.0F, 1.0F, 0.0F}},  {500.0, {1.0F, 0.9F, 0.8F, 0.4F}},
        {600.0, {1.0F, 1.0F, 1.0F, 1.0F}}};
    const reference::ClassificationLut lut(state, reference::LutPurpose::Compositing);
    const double step = 0.7;
    const reference::PreintegrationTable table(lut, step);
    const render::GlTexture lutTexture = uploadLut(lut);
    const render::GlTexture tables = render::GlTexture::create(*gl_, GL_TEXTURE_2D);
    const int height = table.nodes() * reference::PreintegrationTable::kLengths;
    gl_->glTextureStorage2D(tables.id(), 1, GL_RGBA32F, table.nodes(), height);
    gl_->glTextureSubImage2D(tables.id(), 0, 0, 0, table.nodes(), height, GL_RGBA, GL_FLOAT,
                             table.entries().data());
    gl_->glBindTextureUnit(render::ShaderBindings::kClassificationTexture, lutTexture.id());
    gl_->glBindTextureUnit(render::ShaderBindings::kPreintegrationTexture, tables.id());
    std::vector<glm::vec4> inputs;
    for (int i = 0; i < 4000; ++i) {
      const double front = uniform(-700.0, 900.0);
      const double back = i % 5 == 0 ? front + uniform(-3.0, 3.0) : front + uniform(-800.0, 800.0);
      const double length = i % 3 == 0 ? step : uniform(0.0, 2.0 * step);
      inputs.emplace_back(front, back, length, static_cast<float>(i % 5));
    }
    const auto outputs =
        run("#include \"preintegration.glsl\"\n",
            "vec4 p = arg(0u); put(0u, preintegratedPiece(p.x, p.y, p.z)); "
            "put(1u, preintegratedEntry(int(p.w), p.x, p.y));",
            inputs, 1, 2, [&](render::ShaderProgram& program) {
              setLutUniforms(program, lut);
              program.set("uPreintegrationFirstHu", static_cast<float>(table.firstHu()));
              program.set("uPreintegrationLastHu", static_cast<float>(lut.lastHu()));
              program.set("uPreintegrationCellHu", static_cast<float>(table.cellHu()));
              program.set("uPreintegrationCells", table.cells());
              program.set("uPreintegrationStepMm", static_cast<float>(step));
            });
    double worst = 0.0;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      const glm::dvec4 in(inputs[i]);
      const glm::dvec4 piece = table.piece(in.x, in.y, in.z);
      const glm::dvec4 entry = table.entry(static_cast<int>(in.w), in.x, in.y);
      const double difference =
          std::max(test::largestDifference(glm::dvec4(outputs[2 * i]), piece),
                   test::largestDifference(glm::dvec4(outputs[2 * i + 1]), entry));
      worst = std::max(worst, difference);
      QVERIFY2(difference <= 2e-5,
               qPrintable(QString::fromStdString("preintegratedPiece" + describe(in) + ": GPU " +
                                                 describe(glm::dvec4(outputs[2 * i])) + ", CPU " +
                                                 describe(piece))));
    }
    qInfo("preintegration: largest difference %.2e", worst);
  }
};

QTEST_MAIN(ShaderSnippetTwinGLTest)
#include "ShaderSnippetTwinGLTest.moc"
