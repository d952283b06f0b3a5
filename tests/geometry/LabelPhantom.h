#pragma once
// Voxelised ellipsoids for the extraction tests: a label map whose voxel centres inside an
// ellipsoid (given in patient mm) carry the label. Analytic volume and area to compare against.
#include <cmath>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>
#include <vector>

#include "model/Volume.h"

namespace diaphane::test {

struct Ellipsoid {
  glm::dvec3 centre{0.0};  // patient mm
  glm::dvec3 radii{10.0};  // semi-axes along the patient axes, mm
  int label = 1;

  [[nodiscard]] bool contains(const glm::dvec3& p) const {
    const glm::dvec3 q = (p - centre) / radii;
    return glm::dot(q, q) <= 1.0;
  }
  [[nodiscard]] double volume() const {
    return 4.0 / 3.0 * std::numbers::pi * radii.x * radii.y * radii.z;
  }
  // Surface area by the midpoint rule on the (theta, phi) parametrisation; converges far below
  // the 1 % tolerance at this resolution.
  [[nodiscard]] double area() const {
    constexpr int n = 1500;
    double sum = 0.0;
    const double dt = std::numbers::pi / n;
    const double dp = 2.0 * std::numbers::pi / n;
    for (int i = 0; i < n; ++i) {
      const double t = (i + 0.5) * dt;
      for (int j = 0; j < n; ++j) {
        const double p = (j + 0.5) * dp;
        const glm::dvec3 dT(radii.x * std::cos(t) * std::cos(p),
                            radii.y * std::cos(t) * std::sin(p), -radii.z * std::sin(t));
        const glm::dvec3 dP(-radii.x * std::sin(t) * std::sin(p),
                            radii.y * std::sin(t) * std::cos(p), 0.0);
        sum += glm::length(glm::cross(dT, dP));
      }
    }
    return sum * dt * dp;
  }
};

// index->patient with the given spacing, rotated by `degrees` about `axis`, optionally mirrored
// (negative determinant), with the volume centred on the patient origin.
inline glm::dmat4 gridMatrix(glm::ivec3 dims, glm::dvec3 spacing, double degrees, glm::dvec3 axis,
                             bool mirrored) {
  glm::dmat4 m = glm::rotate(glm::dmat4(1.0), glm::radians(degrees), glm::normalize(axis));
  m = m * glm::scale(glm::dmat4(1.0), spacing * glm::dvec3(mirrored ? -1.0 : 1.0, 1.0, 1.0));
  const glm::dvec3 centreIndex = (glm::dvec3(dims) - 1.0) * 0.5;
  const glm::dvec3 centre = glm::dvec3(m * glm::dvec4(centreIndex, 1.0));
  m[3] = glm::dvec4(-centre, 1.0);
  return m;
}

inline Volume labelVolume(glm::ivec3 dims, const glm::dmat4& indexToPatient,
                          const std::vector<Ellipsoid>& shapes) {
  std::vector<std::int16_t> voxels(static_cast<std::size_t>(dims.x) *
                                       static_cast<std::size_t>(dims.y) *
                                       static_cast<std::size_t>(dims.z),
                                   0);
  std::size_t index = 0;
  for (int k = 0; k < dims.z; ++k) {
    for (int j = 0; j < dims.y; ++j) {
      for (int i = 0; i < dims.x; ++i, ++index) {
        const glm::dvec3 p = glm::dvec3(indexToPatient * glm::dvec4(i, j, k, 1.0));
        for (const Ellipsoid& e : shapes) {
          if (e.contains(p)) voxels[index] = static_cast<std::int16_t>(e.label);
        }
      }
    }
  }
  return Volume(dims, indexToPatient, std::move(voxels));
}

}  // namespace diaphane::test
