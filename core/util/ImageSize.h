#pragma once
// "WxH" (e.g. "640x360") as written on the command line, for the render command and the
// benchmarks. Empty when the text is not two positive integers joined by 'x', or when either is
// above `largest`.
#include <glm/glm.hpp>
#include <optional>
#include <string>

namespace diaphane {

[[nodiscard]] std::optional<glm::ivec2> parseImageSize(const std::string& text,
                                                       int largest = 16384);

}  // namespace diaphane
