#include "reference/Compositing.h"

#include <algorithm>
#include <cmath>

namespace diaphane::reference {
namespace {

std::uint32_t pcgHash(std::uint32_t value) {
  const std::uint32_t state = value * 747796405U + 2891336453U;
  const std::uint32_t word = ((state >> ((state >> 28U) + 4U)) ^ state) * 277803737U;
  return (word >> 22U) ^ word;
}

}  // namespace

glm::dvec4 Compositing::correctOpacity(const glm::dvec4& premultiplied, double lengthMm,
                                       double unitDistanceMm) {
  const double alpha = premultiplied.a;
  const double ratio = lengthMm / unitDistanceMm;
  if (alpha <= 0.0) return glm::dvec4(0.0);
  if (alpha >= 1.0) return premultiplied;
  const double corrected = 1.0 - std::pow(1.0 - alpha, ratio);
  return premultiplied * (corrected / alpha);
}

void Compositing::over(glm::dvec4& accumulated, const glm::dvec4& premultiplied) {
  accumulated += (1.0 - accumulated.a) * premultiplied;
}

bool Compositing::restCannotChange8Bit(const glm::dvec4& accumulated) {
  const double rest = 1.0 - accumulated.a;
  for (int channel = 0; channel < 3; ++channel) {
    if (toByte(accumulated[channel]) != toByte(accumulated[channel] + rest)) return false;
  }
  return true;
}

std::uint8_t Compositing::toByte(double value) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(value, 0.0, 1.0) * 255.0));
}

// In float, as the shader does it (shaders/snippets/nodes.glsl, packColor): a float product
// such as 0.3F * 255 is exactly 76.5, while in double it is 76.500003, and the two round apart.
glm::dvec4 Compositing::quantize8(const glm::dvec4& rgba) {
  glm::dvec4 result;
  for (int channel = 0; channel < 4; ++channel) {
    const float scaled = std::clamp(static_cast<float>(rgba[channel]), 0.0F, 1.0F) * 255.0F;
    result[channel] = static_cast<double>(std::floor(scaled + 0.5F)) / 255.0;
  }
  return result;
}

double Compositing::jitter(std::uint32_t x, std::uint32_t y, std::uint32_t seed) {
  const std::uint32_t hash = pcgHash(x + pcgHash(y + pcgHash(seed)));
  return static_cast<double>(hash >> 8U) / 16777216.0;
}

}  // namespace diaphane::reference
