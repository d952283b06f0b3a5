#include "model/Mesh.h"

#include <cmath>

namespace diaphane {

void Bounds::extend(const glm::dvec3& point) {
  if (empty) {
    min = max = point;
    empty = false;
    return;
  }
  min = glm::min(min, point);
  max = glm::max(max, point);
}

Bounds Mesh::bounds() const {
  Bounds box;
  for (const auto& p : positions) box.extend(glm::dvec3(p));
  return box;
}

void Mesh::computeNormals() {
  std::vector<glm::dvec3> sums(positions.size(), glm::dvec3(0.0));
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const glm::dvec3 a(positions[indices[t]]);
    const glm::dvec3 b(positions[indices[t + 1]]);
    const glm::dvec3 c(positions[indices[t + 2]]);
    const glm::dvec3 areaNormal = glm::cross(b - a, c - a);  // length = 2 * area
    for (std::size_t corner = 0; corner < 3; ++corner) sums[indices[t + corner]] += areaNormal;
  }
  normals.resize(positions.size());
  for (std::size_t v = 0; v < sums.size(); ++v) {
    const double length = glm::length(sums[v]);
    normals[v] = length > 0.0 ? glm::vec3(sums[v] / length) : glm::vec3(0.0F, 0.0F, 1.0F);
  }
}

void Mesh::transform(const glm::dmat4& matrix) {
  const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(matrix)));
  const bool flipsOrientation = glm::determinant(glm::dmat3(matrix)) < 0.0;
  for (auto& p : positions) p = glm::vec3(matrix * glm::dvec4(glm::dvec3(p), 1.0));
  for (auto& n : normals) {
    const glm::dvec3 transformed = normalMatrix * glm::dvec3(n);
    const double length = glm::length(transformed);
    if (length > 0.0) n = glm::vec3(transformed / length);
  }
  // A mirroring transform reverses the winding; swap two corners so "outside" stays outside.
  if (flipsOrientation) {
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3)
      std::swap(indices[t + 1], indices[t + 2]);
  }
}

double Mesh::signedVolume() const {
  double sum = 0.0;
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const glm::dvec3 a(positions[indices[t]]);
    const glm::dvec3 b(positions[indices[t + 1]]);
    const glm::dvec3 c(positions[indices[t + 2]]);
    sum += glm::dot(a, glm::cross(b, c));
  }
  return sum / 6.0;
}

double Mesh::surfaceArea() const {
  double sum = 0.0;
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const glm::dvec3 a(positions[indices[t]]);
    const glm::dvec3 b(positions[indices[t + 1]]);
    const glm::dvec3 c(positions[indices[t + 2]]);
    sum += 0.5 * glm::length(glm::cross(b - a, c - a));
  }
  return sum;
}

}  // namespace diaphane
