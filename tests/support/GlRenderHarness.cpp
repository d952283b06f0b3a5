#include "GlRenderHarness.h"

#include <QDir>
#include <QImage>
#include <QOpenGLVersionFunctionsFactory>
#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include "reference/ReferenceRenderer.h"
#include "render/HybridRenderer.h"
#include "render/OffscreenFramebuffer.h"
#include "render/OffscreenGlContext.h"
#include "render/StereoCompositor.h"

namespace diaphane::test {

GlRenderHarness::GlRenderHarness() : context_(std::make_unique<render::OffscreenGlContext>()) {
  if (!context_->isValid()) {
    error_ = context_->error();
    return;
  }
  try {
    renderer_ = std::make_unique<render::HybridRenderer>();
  } catch (const std::exception& failure) {
    error_ = failure.what();
  }
}

GlRenderHarness::~GlRenderHarness() {
  if (context_ && context_->isValid()) (void)context_->makeCurrent();
  renderer_.reset();
}

void GlRenderHarness::setCase(const Case& scene) {
  case_ = &scene;
  if (!renderer_->setCase(scene)) throw std::runtime_error(renderer_->sceneError());
}

glm::dmat4 GlRenderHarness::projectionFor(const Camera& camera, glm::ivec2 size,
                                          const Case& scene) {
  return camera.projection(static_cast<double>(size.x) / size.y, scene.sceneBounds());
}

QOpenGLFunctions_4_5_Core& GlRenderHarness::gl() const { return *context_->functions(); }

void GlRenderHarness::renderInto(const VisualState& state, const glm::dmat4& view,
                                 const glm::dmat4& projection, GLuint framebuffer,
                                 glm::ivec2 size) {
  applySettings({});
  renderer_->render(state, view, projection, framebuffer, size);
}

GlFrame GlRenderHarness::render(const VisualState& state, const Camera& camera, glm::ivec2 size,
                                const render::RendererSettings& settings) {
  return render(state, camera.view(), projectionFor(camera, size, *case_), size, settings);
}

GlFrame GlRenderHarness::render(const VisualState& state, const glm::dmat4& view,
                                const glm::dmat4& projection, glm::ivec2 size,
                                const render::RendererSettings& settings) {
  applySettings(settings);
  auto* gl = context_->functions();
  render::OffscreenFramebuffer target(*gl, size);
  renderer_->render(state, view, projection, target.id(), size);
  GlFrame frame;
  frame.size = size;
  frame.rgba = target.readRgba8TopDown();
  frame.statistics = renderer_->statistics();
  return frame;
}

GlFrame GlRenderHarness::renderStereo(const VisualState& state, const EyeView& left,
                                      const EyeView& right, render::StereoMode mode,
                                      glm::ivec2 size, const render::RendererSettings& settings) {
  applySettings(settings);
  auto* gl = context_->functions();
  render::OffscreenFramebuffer target(*gl, size);
  render::StereoCompositor compositor(*gl);
  compositor.render(*renderer_, state, left, right, mode, target.id(), size);
  GlFrame frame;
  frame.size = size;
  frame.rgba = target.readRgba8TopDown();
  frame.statistics = compositor.statistics();
  return frame;
}

// Tests render the same inputs again to check determinism: that must run every pass, unless a
// test asks for the reuse itself.
void GlRenderHarness::applySettings(const render::RendererSettings& settings) {
  render::RendererSettings used = settings;
  used.reuseUnchangedFrames = settings.reuseUnchangedFrames && frameReuse_;
  used.reuseUnchangedLists = settings.reuseUnchangedLists && listReuse_;
  renderer_->setSettings(used);
}

double GlRenderHarness::stepMm() const { return renderer_->stepMm(); }

reference::ReferenceImage GlRenderHarness::referenceAtGpuSampling(
    const VisualState& state, const Camera& camera, glm::ivec2 size,
    const render::RendererSettings& settings) {
  return referenceAtGpuSampling(state, camera.view(), projectionFor(camera, size, *case_), size,
                                settings);
}

reference::ReferenceImage GlRenderHarness::referenceAtGpuSampling(
    const VisualState& state, const glm::dmat4& view, const glm::dmat4& projection, glm::ivec2 size,
    const render::RendererSettings& settings) {
  renderer_->setSettings(settings);
  reference::ReferenceSettings matched;
  matched.stepMm = renderer_->stepMm();
  matched.jitter = settings.jitter;
  matched.jitterSeed = settings.jitterSeed;
  matched.quantizeFragments = true;
  matched.preintegrated = settings.preintegrated && !settings.paperVariant;
  const reference::ReferenceRenderer reference(*case_);
  return reference.render(state, view, projection, size, matched);
}

GlRenderHarness::ReferenceCheck GlRenderHarness::compareWithReference(
    const std::string& name, const VisualState& state, const Camera& camera, glm::ivec2 size,
    const render::RendererSettings& settings, int maxAbs, double within1) {
  return compareWithReference(name, state, camera.view(), projectionFor(camera, size, *case_), size,
                              settings, maxAbs, within1);
}

GlRenderHarness::ReferenceCheck GlRenderHarness::compareWithReference(
    const std::string& name, const VisualState& state, const glm::dmat4& view,
    const glm::dmat4& projection, glm::ivec2 size, const render::RendererSettings& settings,
    int maxAbs, double within1) {
  const GlFrame frame = render(state, view, projection, size, settings);
  const auto expected =
      referenceAtGpuSampling(state, view, projection, size, settings).toRgba8TopDown();
  ReferenceCheck check;
  const auto difference = compareAndKeep(name, frame, expected, check.passed, maxAbs, within1);
  check.summary = name + ": " + difference.summary();
  check.glErrors = frame.statistics.glErrors;
  return check;
}

std::string testOutputFolder() {
  const std::string folder = std::string(DIAPHANE_BUILD_DIR) + "/test-output";
  QDir().mkpath(QString::fromStdString(folder));
  return folder;
}

void writePng(const std::string& path, glm::ivec2 size, const std::vector<std::uint8_t>& rgba) {
  const QImage image(rgba.data(), size.x, size.y, size.x * 4, QImage::Format_RGBA8888);
  image.save(QString::fromStdString(path), "PNG");
}

reference::ImageDifference compareAndKeep(const std::string& name, const GlFrame& frame,
                                          const std::vector<std::uint8_t>& expected, bool& passed,
                                          int maxAbs, double minFractionWithin1) {
  const reference::ImageDifference difference =
      reference::ImageDifference::between(frame.rgba, expected);
  passed = difference.maxAbs <= maxAbs && difference.fractionPixelsWithin1 >= minFractionWithin1;
  if (!passed) {
    const std::string base = testOutputFolder() + "/" + name;
    writePng(base + "-gl.png", frame.size, frame.rgba);
    writePng(base + "-expected.png", frame.size, expected);
    std::vector<std::uint8_t> diff(expected.size(), 255);
    for (std::size_t i = 0; i < expected.size(); ++i) {
      if (i % 4 == 3) continue;
      diff[i] = static_cast<std::uint8_t>(
          std::min(255, 32 * std::abs(int{frame.rgba[i]} - int{expected[i]})));
    }
    writePng(base + "-diff.png", frame.size, diff);
    qWarning("%s: images kept in %s-{gl,expected,diff}.png", name.c_str(), base.c_str());
  }
  return difference;
}

}  // namespace diaphane::test
