#pragma once
// Renders a scene with the GL renderer into an offscreen target and with the CPU reference at
// the same sampling, and compares them. A failing comparison writes the GL image, the reference
// and an amplified difference image (PNG) under <build>/test-output/<name>-*.png, and says where.
#include <QOpenGLFunctions_4_5_Core>
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "model/Camera.h"
#include "model/Case.h"
#include "model/StereoRig.h"
#include "reference/ImageDifference.h"
#include "reference/ReferenceImage.h"
#include "render/FrameStatistics.h"
#include "render/RendererSettings.h"
#include "render/StereoMode.h"

namespace diaphane::render {
class HybridRenderer;
class OffscreenGlContext;
}  // namespace diaphane::render

namespace diaphane::test {

struct GlFrame {
  glm::ivec2 size{0};
  std::vector<std::uint8_t> rgba;  // top-down
  render::FrameStatistics statistics;
};

class GlRenderHarness {
 public:
  GlRenderHarness();
  ~GlRenderHarness();

  [[nodiscard]] bool isValid() const { return error_.empty(); }
  [[nodiscard]] const std::string& error() const { return error_; }

  // Uploads the scene (once per scene; the harness keeps a pointer, keep it alive).
  void setCase(const Case& scene);
  [[nodiscard]] GlFrame render(const VisualState& state, const Camera& camera, glm::ivec2 size,
                               const render::RendererSettings& settings = {});
  // Off by default: every render() runs every pass (RendererSettings::reuseUnchangedFrames and
  // reuseUnchangedLists).
  void allowFrameReuse(bool allowed) { frameReuse_ = allowed; }
  void allowListReuse(bool allowed) { listReuse_ = allowed; }
  // The same with the matrices given, for cameras whose planes are not fitted to the scene.
  [[nodiscard]] GlFrame render(const VisualState& state, const glm::dmat4& view,
                               const glm::dmat4& projection, glm::ivec2 size,
                               const render::RendererSettings& settings = {});
  // Both eyes through render::StereoCompositor into one target of `size`.
  [[nodiscard]] GlFrame renderStereo(const VisualState& state, const EyeView& left,
                                     const EyeView& right, render::StereoMode mode, glm::ivec2 size,
                                     const render::RendererSettings& settings = {});
  // The reference at the GL renderer's sampling for `settings` (step, jitter, RGBA8 nodes).
  [[nodiscard]] reference::ReferenceImage referenceAtGpuSampling(
      const VisualState& state, const Camera& camera, glm::ivec2 size,
      const render::RendererSettings& settings = {});
  [[nodiscard]] reference::ReferenceImage referenceAtGpuSampling(
      const VisualState& state, const glm::dmat4& view, const glm::dmat4& projection,
      glm::ivec2 size, const render::RendererSettings& settings = {});
  [[nodiscard]] double stepMm() const;

  struct ReferenceCheck {
    bool passed = false;
    std::string summary;  // the name and the error measures
    unsigned glErrors = 0;
  };
  // Renders on the GPU and at the GPU's sampling on the CPU, and compares: at most `maxAbs` LSB
  // and at least `within1` of the pixels within 1 LSB. Keeps the images on failure.
  [[nodiscard]] ReferenceCheck compareWithReference(const std::string& name,
                                                    const VisualState& state, const Camera& camera,
                                                    glm::ivec2 size,
                                                    const render::RendererSettings& settings = {},
                                                    int maxAbs = 2, double within1 = 0.999);
  [[nodiscard]] ReferenceCheck compareWithReference(const std::string& name,
                                                    const VisualState& state,
                                                    const glm::dmat4& view,
                                                    const glm::dmat4& projection, glm::ivec2 size,
                                                    const render::RendererSettings& settings = {},
                                                    int maxAbs = 2, double within1 = 0.999);

  static glm::dmat4 projectionFor(const Camera& camera, glm::ivec2 size, const Case& scene);

  // For code under test that renders with the harness's renderer in the harness's context (the
  // OpenXR session): the context's GL functions, and a frame into a framebuffer of its own.
  [[nodiscard]] QOpenGLFunctions_4_5_Core& gl() const;
  void renderInto(const VisualState& state, const glm::dmat4& view, const glm::dmat4& projection,
                  GLuint framebuffer, glm::ivec2 size);

 private:
  void applySettings(const render::RendererSettings& settings);

  bool frameReuse_ = false;
  bool listReuse_ = false;
  std::unique_ptr<render::OffscreenGlContext> context_;
  std::unique_ptr<render::HybridRenderer> renderer_;
  const Case* case_ = nullptr;
  std::string error_;
};

// The colour difference; on failure of `passed`, writes the three images named after `name`.
reference::ImageDifference compareAndKeep(const std::string& name, const GlFrame& frame,
                                          const std::vector<std::uint8_t>& expected, bool& passed,
                                          int maxAbs, double minFractionWithin1);
// Writes a top-down RGBA8 image as PNG.
void writePng(const std::string& path, glm::ivec2 size, const std::vector<std::uint8_t>& rgba);
std::string testOutputFolder();

}  // namespace diaphane::test
