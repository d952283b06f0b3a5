#pragma once
// An RGBA8 framebuffer object to render into without a window (tests, command line,
// benchmarks), with readback to top-down RGBA8 rows.
#include <QOpenGLFunctions_4_5_Core>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "render/GlObject.h"

namespace diaphane::render {

class OffscreenFramebuffer {
 public:
  OffscreenFramebuffer(QOpenGLFunctions_4_5_Core& gl, glm::ivec2 size);

  [[nodiscard]] GLuint id() const { return framebuffer_.id(); }
  [[nodiscard]] glm::ivec2 size() const { return size_; }
  [[nodiscard]] GLuint colorTexture() const { return color_.id(); }
  [[nodiscard]] std::vector<std::uint8_t> readRgba8TopDown();

 private:
  QOpenGLFunctions_4_5_Core& gl_;
  glm::ivec2 size_;
  GlTexture color_;
  GlFramebuffer framebuffer_;
};

}  // namespace diaphane::render
