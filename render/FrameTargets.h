#pragma once
// The per-pixel images of a frame, sized to the target and kept while the size stays:
//   heads     r32ui, each pixel's newest list node (the list pass's colour attachment, so that
//             it is cleared in order with the draws);
//   counts    r32ui, fragments per pixel (depth complexity);
//   depth     32F depth of the opaque pre-pass and of the opaque-surfaces pass;
//   surfaces  rg32ui (colour, t) of each pixel's nearest opaque fragment;
//   resolved  rgba8, the resolve's output, blitted to the target.
#include <QOpenGLFunctions_4_5_Core>
#include <cstdint>
#include <glm/glm.hpp>

#include "render/GlObject.h"

namespace diaphane::render {

class GpuMemoryCheck;

class FrameTargets {
 public:
  static constexpr std::uint64_t kBytesPerPixel = 4 + 4 + 4 + 4 + 8;

  FrameTargets(QOpenGLFunctions_4_5_Core& gl, GpuMemoryCheck& memory);

  // Allocates the targets for `size` unless they already have it. False, with none left, when
  // the GPU refused them: the next frame tries again.
  [[nodiscard]] bool ensure(glm::ivec2 size);
  [[nodiscard]] glm::ivec2 size() const { return size_; }

  [[nodiscard]] GLuint heads() const { return heads_.id(); }
  [[nodiscard]] GLuint counts() const { return counts_.id(); }
  [[nodiscard]] GLuint surfaces() const { return surfaces_.id(); }
  [[nodiscard]] GLuint resolved() const { return resolved_.id(); }
  [[nodiscard]] GLuint depthFramebuffer() const { return depthFramebuffer_.id(); }
  [[nodiscard]] GLuint headsFramebuffer() const { return headsFramebuffer_.id(); }
  [[nodiscard]] GLuint surfacesFramebuffer() const { return surfacesFramebuffer_.id(); }
  [[nodiscard]] GLuint resolvedFramebuffer() const { return resolvedFramebuffer_.id(); }

 private:
  [[nodiscard]] GlTexture texture(GLenum format, glm::ivec2 size);
  // A framebuffer with `color` as its first colour attachment (0: none) and `depth` (0: none).
  [[nodiscard]] GlFramebuffer framebuffer(GLuint color, GLuint depth);
  void release();

  QOpenGLFunctions_4_5_Core& gl_;
  GpuMemoryCheck& memory_;
  glm::ivec2 size_{0};
  GlTexture heads_;
  GlTexture counts_;
  GlTexture depth_;
  GlTexture surfaces_;
  GlTexture resolved_;
  GlFramebuffer depthFramebuffer_;
  GlFramebuffer headsFramebuffer_;
  GlFramebuffer surfacesFramebuffer_;
  GlFramebuffer resolvedFramebuffer_;
};

}  // namespace diaphane::render
