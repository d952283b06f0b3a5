#pragma once
// The GL limits the renderer sizes its resources by (volume bricking, node buffer splitting).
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
};

}  // namespace diaphane::render
