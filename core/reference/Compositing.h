#pragma once
// Front-to-back compositing of premultiplied RGBA, as both renderers do it. The GLSL twin is
// shaders/snippets/compositing.glsl; keep the two in step.
#include <cstdint>
#include <glm/glm.hpp>

namespace diaphane::reference {

class Compositing {
 public:
  // a' = 1 - (1 - a)^(length / unit), with the colour scaled alike so it stays premultiplied.
  [[nodiscard]] static glm::dvec4 correctOpacity(const glm::dvec4& premultiplied, double lengthMm,
                                                 double unitDistanceMm);
  // The over operator, front to back: C += (1 - A) c; A += (1 - A) a.
  static void over(glm::dvec4& accumulated, const glm::dvec4& premultiplied);
  // Whatever lies behind adds at most (1 - A) to each channel, so once that cannot move any
  // channel to another 8-bit value the march may stop without changing the image.
  [[nodiscard]] static bool restCannotChange8Bit(const glm::dvec4& accumulated);
  // What the node buffer stores: each channel rounded to 8 bits.
  [[nodiscard]] static glm::dvec4 quantize8(const glm::dvec4& rgba);
  [[nodiscard]] static std::uint8_t toByte(double value);
  // The start offset of a pixel's march, in [0, 1) steps, from a deterministic hash of the
  // pixel and the seed (PCG; the same integer arithmetic as the shader).
  [[nodiscard]] static double jitter(std::uint32_t x, std::uint32_t y, std::uint32_t seed);
};

}  // namespace diaphane::reference
