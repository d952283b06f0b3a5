#pragma once
// The GL limits the renderer sizes its resources by (volume bricking, node buffer splitting).
#include <QOpenGLFunctions_4_5_Core>
#include <cstdint>
#include <string>

namespace diaphane::render {

struct GlLimits {
  std::string vendor;
  std::string renderer;
  std::string version;
  int max3dTextureSize = 0;
  std::int64_t maxShaderStorageBlockSize = 0;  // bytes per SSBO binding
  int maxShaderStorageBufferBindings = 0;

  // The limits of the current context.
  [[nodiscard]] static GlLimits query(QOpenGLFunctions_4_5_Core& gl);
};

}  // namespace diaphane::render
