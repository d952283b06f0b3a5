#include "render/StereoCompositor.h"

#include <algorithm>
#include <array>
#include <limits>

#include "render/GlStateScope.h"
#include "render/HybridRenderer.h"
#include "render/OffscreenFramebuffer.h"
#include "render/ShaderBindings.h"
#include "render/ShaderProgram.h"
#include "util/Stopwatch.h"

namespace diaphane::render {
namespace {

// Both eyes' costs, and the larger of what each held.
FrameStatistics combined(const FrameStatistics& left, const FrameStatistics& right) {
  FrameStatistics both = right;
  both.depthPassMs += left.depthPassMs;
  both.listPassMs += left.listPassMs;
  both.resolvePassMs += left.resolvePassMs;
  both.totalGpuMs += left.totalGpuMs;
  both.meshWallMs += left.meshWallMs;
  both.resolveWallMs += left.resolveWallMs;
  both.attempts += left.attempts;
  both.glErrors += left.glErrors;
  both.fragments = std::max(left.fragments, right.fragments);
  both.fragmentsNeeded = std::max(left.fragmentsNeeded, right.fragmentsNeeded);
  both.maxListLength = std::max(left.maxListLength, right.maxListLength);
  both.pixelsPastLayerLimit = std::max(left.pixelsPastLayerLimit, right.pixelsPastLayerLimit);
  both.fallbackActive = left.fallbackActive || right.fallbackActive;
  both.frameSkipped = left.frameSkipped || right.frameSkipped;
  if (left.omittedSegments.size() > right.omittedSegments.size())
    both.omittedSegments = left.omittedSegments;
  if (!both.gpuMemoryFailure) both.gpuMemoryFailure = left.gpuMemoryFailure;
  return both;
}

}  // namespace

StereoCompositor::StereoCompositor(QOpenGLFunctions_4_5_Core& gl)
    : gl_(gl), emptyVertexArray_(GlVertexArray::create(gl)) {}

StereoCompositor::~StereoCompositor() = default;

glm::ivec2 StereoCompositor::eyeSize(StereoMode mode, glm::ivec2 size) {
  if (mode == StereoMode::SideBySide) return {std::max(1, size.x / 2), std::max(1, size.y)};
  return glm::max(size, glm::ivec2(1));
}

void StereoCompositor::render(HybridRenderer& renderer, const VisualState& state,
                              const EyeView& left, const EyeView& right, StereoMode mode,
                              GLuint framebuffer, glm::ivec2 size) {
  beginPair(renderer, state, left, right, mode, framebuffer, size);
  while (!advancePair(std::numeric_limits<double>::infinity())) {}
}

void StereoCompositor::beginPair(HybridRenderer& renderer, const VisualState& state,
                                 const EyeView& left, const EyeView& right, StereoMode mode,
                                 GLuint framebuffer, glm::ivec2 size) {
  abandonPair();
  pending_ = PendingPair{&renderer, state, left, right, mode, framebuffer, size, false, {}};
  beginEye(pending_->left, left_);
}

void StereoCompositor::beginEye(const EyeView& eye, std::unique_ptr<OffscreenFramebuffer>& target) {
  const glm::ivec2 size = eyeSize(pending_->mode, pending_->size);
  if (!target || target->size() != size) target = std::make_unique<OffscreenFramebuffer>(gl_, size);
  pending_->renderer->beginFrame(pending_->state, eye.view, eye.projection, target->id(), size);
}

bool StereoCompositor::advancePair(double sliceMs) {
  if (!pending_) return true;
  const Stopwatch slice;
  while (pending_->renderer->advanceFrame(sliceMs - slice.elapsedMs())) {
    if (pending_->rightEye) {
      statistics_ = combined(pending_->leftStatistics, pending_->renderer->statistics());
      combine(*pending_);
      pending_.reset();
      return true;
    }
    pending_->leftStatistics = pending_->renderer->statistics();
    pending_->rightEye = true;
    beginEye(pending_->right, right_);
    if (slice.elapsedMs() >= sliceMs) return false;
  }
  return false;
}

double StereoCompositor::pairProgress() const {
  if (!pending_) return 1.0;
  return 0.5 * ((pending_->rightEye ? 1.0 : 0.0) + pending_->renderer->frameProgress());
}

void StereoCompositor::abandonPair() {
  if (pending_) pending_->renderer->abandonFrame();
  pending_.reset();
}

void StereoCompositor::combine(const PendingPair& pair) {
  if (pair.mode == StereoMode::Anaglyph) {
    combineAnaglyph(pair.framebuffer, pair.size);
    return;
  }
  const glm::ivec2 eye = eyeSize(pair.mode, pair.size);
  const std::array<float, 4> background{0.0F, 0.0F, 0.0F, 1.0F};
  gl_.glClearNamedFramebufferfv(pair.framebuffer, GL_COLOR, 0, background.data());
  gl_.glBlitNamedFramebuffer(left_->id(), pair.framebuffer, 0, 0, eye.x, eye.y, 0, 0, eye.x, eye.y,
                             GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl_.glBlitNamedFramebuffer(right_->id(), pair.framebuffer, 0, 0, eye.x, eye.y, eye.x, 0,
                             2 * eye.x, eye.y, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void StereoCompositor::combineAnaglyph(GLuint framebuffer, glm::ivec2 size) {
  const GlStateScope restoreState(gl_);
  if (!anaglyph_)
    anaglyph_ = std::make_unique<ShaderProgram>(gl_, "fullscreen.vert", "anaglyph.frag");
  gl_.glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  gl_.glViewport(0, 0, size.x, size.y);
  gl_.glDisable(GL_DEPTH_TEST);
  gl_.glDisable(GL_BLEND);
  gl_.glBindTextureUnit(ShaderBindings::kLeftEyeTexture, left_->colorTexture());
  gl_.glBindTextureUnit(ShaderBindings::kRightEyeTexture, right_->colorTexture());
  anaglyph_->use();
  gl_.glBindVertexArray(emptyVertexArray_.id());
  gl_.glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace diaphane::render
