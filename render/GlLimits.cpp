#include "render/GlLimits.h"

namespace diaphane::render {
namespace {

std::string glString(QOpenGLFunctions_4_5_Core& gl, GLenum name) {
  const auto* text = gl.glGetString(name);
  return text != nullptr ? std::string(reinterpret_cast<const char*>(text)) : std::string();
}

}  // namespace

GlLimits GlLimits::query(QOpenGLFunctions_4_5_Core& gl) {
  GlLimits limits;
  limits.vendor = glString(gl, GL_VENDOR);
  limits.renderer = glString(gl, GL_RENDERER);
  limits.version = glString(gl, GL_VERSION);
  gl.glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &limits.max3dTextureSize);
  GLint64 blockSize = 0;
  gl.glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &blockSize);
  limits.maxShaderStorageBlockSize = blockSize;
  gl.glGetIntegerv(GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS, &limits.maxShaderStorageBufferBindings);
  return limits;
}

}  // namespace diaphane::render
