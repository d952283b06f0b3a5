#pragma once
// Two-sided Blinn-Phong with a headlight, for mesh fragments and (as an option) for the volume's
// gradient. With the light at the eye the half vector is the view vector, so both terms depend
// on |n . v| only. The GLSL twin is shaders/snippets/shading.glsl.
#include <glm/glm.hpp>

namespace diaphane::reference {

class SurfaceShading {
 public:
  static constexpr double kAmbient = 0.3;
  static constexpr double kDiffuse = 0.7;
  static constexpr double kSpecular = 0.25;
  static constexpr double kShininess = 24.0;

  // Premultiplied shaded colour of a surface of sRGB `color` and `opacity`.
  [[nodiscard]] static glm::dvec4 shadeSurface(const glm::dvec3& color, double opacity,
                                               const glm::dvec3& normal, const glm::dvec3& toEye);
  // Shades an already premultiplied sample; a zero normal leaves it unchanged.
  [[nodiscard]] static glm::dvec4 shadePremultiplied(const glm::dvec4& sample,
                                                     const glm::dvec3& normal,
                                                     const glm::dvec3& toEye);
};

}  // namespace diaphane::reference
