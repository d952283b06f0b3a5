#include "render/OffscreenFramebuffer.h"

#include <algorithm>

namespace diaphane::render {

OffscreenFramebuffer::OffscreenFramebuffer(QOpenGLFunctions_4_5_Core& gl, glm::ivec2 size)
    : gl_(gl),
      size_(size),
      color_(GlTexture::create(gl, GL_TEXTURE_2D)),
      framebuffer_(GlFramebuffer::create(gl)) {
  gl_.glTextureStorage2D(color_.id(), 1, GL_RGBA8, size.x, size.y);
  gl_.glNamedFramebufferTexture(framebuffer_.id(), GL_COLOR_ATTACHMENT0, color_.id(), 0);
}

std::vector<std::uint8_t> OffscreenFramebuffer::readRgba8TopDown() {
  const auto rowBytes = static_cast<std::size_t>(size_.x) * 4U;
  std::vector<std::uint8_t> bottomUp(rowBytes * static_cast<std::size_t>(size_.y));
  GLint alignment = 4;
  gl_.glGetIntegerv(GL_PACK_ALIGNMENT, &alignment);
  gl_.glPixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.glGetTextureImage(color_.id(), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                        static_cast<GLsizei>(bottomUp.size()), bottomUp.data());
  gl_.glPixelStorei(GL_PACK_ALIGNMENT, alignment);
  std::vector<std::uint8_t> topDown(bottomUp.size());
  for (int y = 0; y < size_.y; ++y) {
    const auto source =
        bottomUp.begin() + static_cast<std::ptrdiff_t>(rowBytes * static_cast<std::size_t>(y));
    std::copy(source, source + static_cast<std::ptrdiff_t>(rowBytes),
              topDown.begin() + static_cast<std::ptrdiff_t>(
                                    rowBytes * static_cast<std::size_t>(size_.y - 1 - y)));
  }
  return topDown;
}

}  // namespace diaphane::render
