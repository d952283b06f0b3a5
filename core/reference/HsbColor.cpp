#include "reference/HsbColor.h"

#include <algorithm>
#include <cmath>

namespace diaphane::reference {

glm::dvec3 HsbColor::fromRgb(const glm::dvec3& rgb) {
  const double maximum = std::max({rgb.r, rgb.g, rgb.b});
  const double minimum = std::min({rgb.r, rgb.g, rgb.b});
  const double chroma = maximum - minimum;
  double hue = 0.0;
  if (chroma > 0.0) {
    if (maximum == rgb.r)
      hue = std::fmod((rgb.g - rgb.b) / chroma + 6.0, 6.0);
    else if (maximum == rgb.g)
      hue = (rgb.b - rgb.r) / chroma + 2.0;
    else
      hue = (rgb.r - rgb.g) / chroma + 4.0;
  }
  const double saturation = maximum > 0.0 ? chroma / maximum : 0.0;
  return {hue * 60.0, saturation, maximum};
}

glm::dvec3 HsbColor::toRgb(const glm::dvec3& hsb) {
  const double hue = std::fmod(std::fmod(hsb.x, 360.0) + 360.0, 360.0) / 60.0;
  const double chroma = hsb.z * hsb.y;
  const double second = chroma * (1.0 - std::abs(std::fmod(hue, 2.0) - 1.0));
  glm::dvec3 rgb(0.0);
  switch (static_cast<int>(hue)) {
    case 0: rgb = {chroma, second, 0.0}; break;
    case 1: rgb = {second, chroma, 0.0}; break;
    case 2: rgb = {0.0, chroma, second}; break;
    case 3: rgb = {0.0, second, chroma}; break;
    case 4: rgb = {second, 0.0, chroma}; break;
    default: rgb = {chroma, 0.0, second}; break;
  }
  return rgb + glm::dvec3(hsb.z - chroma);
}

glm::dvec3 HsbColor::adjust(const glm::dvec3& rgb, const ColorAdjustment& adjustment) {
  if (adjustment.isIdentity()) return rgb;
  glm::dvec3 hsb = fromRgb(glm::clamp(rgb, 0.0, 1.0));
  hsb.x += adjustment.hueDegrees;
  hsb.y = std::clamp(hsb.y * adjustment.saturation, 0.0, 1.0);
  const double brightened = hsb.z + adjustment.brightness;
  hsb.z = std::clamp((brightened - 0.5) * adjustment.contrast + 0.5, 0.0, 1.0);
  return toRgb(hsb);
}

}  // namespace diaphane::reference
