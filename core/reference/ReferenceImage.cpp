#include "reference/ReferenceImage.h"

#include "reference/Compositing.h"

namespace diaphane::reference {

std::vector<std::uint8_t> ReferenceImage::toRgba8TopDown() const {
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(size.x) *
                                   static_cast<std::size_t>(size.y) * 4U);
  for (int y = 0; y < size.y; ++y) {
    for (int x = 0; x < size.x; ++x) {
      const glm::dvec3& c = color[static_cast<std::size_t>(x + size.x * y)];
      const std::size_t out = 4U * static_cast<std::size_t>(x + size.x * (size.y - 1 - y));
      for (int channel = 0; channel < 3; ++channel) {
        pixels[out + static_cast<std::size_t>(channel)] = Compositing::toByte(c[channel]);
      }
      pixels[out + 3] = 255;
    }
  }
  return pixels;
}

}  // namespace diaphane::reference
