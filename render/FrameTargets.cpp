#include "render/FrameTargets.h"

#include "render/GpuMemoryCheck.h"

namespace diaphane::render {

FrameTargets::FrameTargets(QOpenGLFunctions_4_5_Core& gl, GpuMemoryCheck& memory)
    : gl_(gl), memory_(memory) {}

GlTexture FrameTargets::texture(GLenum format, glm::ivec2 size) {
  GlTexture texture = GlTexture::create(gl_, GL_TEXTURE_2D);
  gl_.glTextureStorage2D(texture.id(), 1, format, size.x, size.y);
  return texture;
}

GlFramebuffer FrameTargets::framebuffer(GLuint color, GLuint depth) {
  GlFramebuffer framebuffer = GlFramebuffer::create(gl_);
  if (color != 0)
    gl_.glNamedFramebufferTexture(framebuffer.id(), GL_COLOR_ATTACHMENT0, color, 0);
  else
    gl_.glNamedFramebufferDrawBuffer(framebuffer.id(), GL_NONE);
  if (depth != 0) gl_.glNamedFramebufferTexture(framebuffer.id(), GL_DEPTH_ATTACHMENT, depth, 0);
  return framebuffer;
}

bool FrameTargets::ensure(glm::ivec2 size) {
  if (size == size_) return true;
  release();
  heads_ = texture(GL_R32UI, size);
  counts_ = texture(GL_R32UI, size);
  depth_ = texture(GL_DEPTH_COMPONENT32F, size);
  resolved_ = texture(GL_RGBA8, size);
  surfaces_ = texture(GL_RG32UI, size);
  const std::uint64_t bytes =
      kBytesPerPixel * static_cast<std::uint64_t>(size.x) * static_cast<std::uint64_t>(size.y);
  if (!memory_.succeeded(GpuResource::FrameTargets, bytes)) {
    release();
    return false;
  }
  depthFramebuffer_ = framebuffer(0, depth_.id());
  resolvedFramebuffer_ = framebuffer(resolved_.id(), 0);
  headsFramebuffer_ = framebuffer(heads_.id(), 0);
  surfacesFramebuffer_ = framebuffer(surfaces_.id(), depth_.id());
  size_ = size;
  return true;
}

void FrameTargets::release() {
  depthFramebuffer_.reset();
  resolvedFramebuffer_.reset();
  headsFramebuffer_.reset();
  surfacesFramebuffer_.reset();
  heads_.reset();
  counts_.reset();
  depth_.reset();
  resolved_.reset();
  surfaces_.reset();
  size_ = glm::ivec2(0);
}

}  // namespace diaphane::render
