#pragma once
// Draws a stereo pair with the hybrid renderer. Each eye is an ordinary frame of the renderer,
// at the eye's own size, with the eye's view and projection (StereoRig): exactly the mono frame
// of that eye, transparency included. Side by side, the two frames are copied 1:1 into the
// halves of the target; as an anaglyph, red comes from the left frame and green and blue from
// the right one. The eye frames are kept between calls while their size stays.
#include <QOpenGLFunctions_4_5_Core>
#include <glm/glm.hpp>
#include <memory>
#include <optional>

#include "model/StereoRig.h"
#include "model/VisualState.h"
#include "render/FrameStatistics.h"
#include "render/GlObject.h"
#include "render/StereoMode.h"

namespace diaphane::render {

class HybridRenderer;
class OffscreenFramebuffer;
class ShaderProgram;

class StereoCompositor {
 public:
  explicit StereoCompositor(QOpenGLFunctions_4_5_Core& gl);
  ~StereoCompositor();  // defined where OffscreenFramebuffer is complete
  StereoCompositor(const StereoCompositor&) = delete;
  StereoCompositor& operator=(const StereoCompositor&) = delete;

  // The size each eye is rendered at for a target of `size`: half the width side by side (an
  // odd last column stays background), the whole target as an anaglyph.
  [[nodiscard]] static glm::ivec2 eyeSize(StereoMode mode, glm::ivec2 size);

  // Renders both eyes of `state` into `framebuffer` (of `size`); `mode` must not be Off.
  void render(HybridRenderer& renderer, const VisualState& state, const EyeView& left,
              const EyeView& right, StereoMode mode, GLuint framebuffer, glm::ivec2 size);
  // The same in pieces (HybridRenderer::beginFrame and advanceFrame for each eye, then the
  // combination): true once the pair is in `framebuffer`. The renderer, `framebuffer` and this
  // compositor must stay until then; the pair is the one render() gives.
  void beginPair(HybridRenderer& renderer, const VisualState& state, const EyeView& left,
                 const EyeView& right, StereoMode mode, GLuint framebuffer, glm::ivec2 size);
  bool advancePair(double sliceMs);
  [[nodiscard]] bool pairInProgress() const { return pending_.has_value(); }
  [[nodiscard]] double pairProgress() const;
  void abandonPair();
  // The frame statistics of both eyes: times added, counts of the larger.
  [[nodiscard]] const FrameStatistics& statistics() const { return statistics_; }

 private:
  struct PendingPair {
    HybridRenderer* renderer;
    VisualState state;
    EyeView left;
    EyeView right;
    StereoMode mode;
    GLuint framebuffer;
    glm::ivec2 size;
    bool rightEye = false;  // the left eye is done
    FrameStatistics leftStatistics;
  };

  void beginEye(const EyeView& eye, std::unique_ptr<OffscreenFramebuffer>& target);
  void combine(const PendingPair& pair);
  void combineAnaglyph(GLuint framebuffer, glm::ivec2 size);

  QOpenGLFunctions_4_5_Core& gl_;
  std::unique_ptr<OffscreenFramebuffer> left_;
  std::unique_ptr<OffscreenFramebuffer> right_;
  std::unique_ptr<ShaderProgram> anaglyph_;
  GlVertexArray emptyVertexArray_;
  FrameStatistics statistics_;
  std::optional<PendingPair> pending_;
};

}  // namespace diaphane::render
