#include "util/ImageSize.h"

#include <cstdio>

namespace diaphane {

std::optional<glm::ivec2> parseImageSize(const std::string& text, int largest) {
  int width = 0;
  int height = 0;
  char separator = 0;
  char rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &width, &separator, &height, &rest) != 3 ||
      separator != 'x' || width < 1 || height < 1 || width > largest || height > largest) {
    return std::nullopt;
  }
  return glm::ivec2(width, height);
}

}  // namespace diaphane
