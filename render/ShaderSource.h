#pragma once
// Loads a GLSL program source from the embedded resources (:/shaders), prepends the #version
// line and the given defines, and expands `#include "name.glsl"` from :/shaders/snippets, each
// file once (the snippets also carry include guards).
#include <string>
#include <vector>

namespace diaphane::render {

class ShaderSource {
 public:
  // Throws std::runtime_error naming the file when a source or an include is missing.
  [[nodiscard]] static std::string load(const std::string& name,
                                        const std::vector<std::string>& defines = {});
};

}  // namespace diaphane::render
