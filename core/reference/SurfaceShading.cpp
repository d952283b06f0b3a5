#include "reference/SurfaceShading.h"

#include <algorithm>
#include <cmath>

namespace diaphane::reference {
namespace {

// |n . v| for unit v; 1 (unlit) when the normal vanishes.
double facing(const glm::dvec3& normal, const glm::dvec3& toEye) {
  const double length = glm::length(normal);
  if (!(length > 1e-12)) return -1.0;
  return std::abs(glm::dot(normal / length, toEye));
}

}  // namespace

glm::dvec4 SurfaceShading::shadeSurface(const glm::dvec3& color, double opacity,
                                        const glm::dvec3& normal, const glm::dvec3& toEye) {
  return shadePremultiplied(glm::dvec4(color * opacity, opacity), normal, toEye);
}

glm::dvec4 SurfaceShading::shadePremultiplied(const glm::dvec4& sample, const glm::dvec3& normal,
                                              const glm::dvec3& toEye) {
  const double cosine = facing(normal, toEye);
  if (cosine < 0.0) return sample;
  const double specular = kSpecular * std::pow(cosine, kShininess);
  const glm::dvec3 rgb = glm::dvec3(sample) * (kAmbient + kDiffuse * cosine) + specular * sample.a;
  return {glm::clamp(rgb, 0.0, sample.a), sample.a};
}

}  // namespace diaphane::reference
