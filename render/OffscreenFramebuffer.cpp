#include "OffscreenFramebuffer.h"

#include <algorithm>

namespace diaphane::render {

OffscreenFramebuffer::OffscreenFramebuffer(QOpenGLFunctions_4_5_Core& gl, glm::ivec2 size)
    : gl_(gl), size_(size) {
  gl_.glCreateTextures(GL_TEXTURE_2D, 1, &color_);
  gl_.glTextureStorage2D(color_, 1, GL_RGBA8, size.x, size.y);
  gl_.glCreateFramebuffers(1, &framebuffer_);
  gl_.glNamedFramebufferTexture(framebuffer_, GL_COLOR_ATTACHMENT0, color_, 0);
}

OffscreenFramebuffer::~OffscreenFramebuffer() {
  gl_.glDeleteFramebuffers(1, &framebuffer_);
  gl_.glDeleteTextures(1, &color_);
}

std::vector<std::uint8_t> OffscreenFramebuffer::readRgba8TopDown() {
  const auto rowBytes = static_cast<std::size_t>(size_.x) * 4U;
  std::vector<std::uint8_t> bottomUp(rowBytes * static_cast<std::size_t>(size_.y));
  gl_.glPixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.glGetTextureImage(color_, 0, GL_RGBA, GL_UNSIGNED_BYTE, static_cast<GLsizei>(bottomUp.size()),
                        bottomUp.data());
  std::vector<std::uint8_t> topDown(bottomUp.size());
  for (int y = 0; y < size_.y; ++y) {
    const auto source = bottomUp.begin() + static_cast<std::ptrdiff_t>(rowBytes * static_cast<std::size_t>(y));
    std::copy(source, source + static_cast<std::ptrdiff_t>(rowBytes),
              topDown.begin() + static_cast<std::ptrdiff_t>(rowBytes * static_cast<std::size_t>(size_.y - 1 - y)));
  }
  return topDown;
}

}  // namespace diaphane::render
