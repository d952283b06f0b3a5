#pragma once
// GLSL program sources: a file from the embedded resources (:/shaders), or a text, with the
// #version line, the binding points of ShaderBindings and the given defines prepended, and
// `#include "name.glsl"` expanded from :/shaders/snippets, each file once (the snippets also
// carry include guards).
#include <string>
#include <vector>

namespace diaphane::render {

class ShaderSource {
 public:
  // Throws std::runtime_error naming the file when a source or an include is missing.
  [[nodiscard]] static std::string load(const std::string& name,
                                        const std::vector<std::string>& defines = {});
  // The same for a source given as text (tests compile snippets this way).
  [[nodiscard]] static std::string fromText(const std::string& text,
                                            const std::vector<std::string>& defines = {});
};

}  // namespace diaphane::render
