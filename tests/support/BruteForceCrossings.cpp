#include "BruteForceCrossings.h"

#include <algorithm>
#include <cmath>

namespace diaphane::test {
namespace {

constexpr double kEdge = 1e-9;

void addCrossings(const Mesh& mesh, std::uint32_t segment, const reference::PixelRay& ray,
                  double tMin, double tMax, bool& ambiguous, std::vector<Crossing>& crossings) {
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const glm::dvec3 a(mesh.positions[mesh.indices[i]]);
    const glm::dvec3 b(mesh.positions[mesh.indices[i + 1]]);
    const glm::dvec3 c(mesh.positions[mesh.indices[i + 2]]);
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double denominator = glm::dot(n, ray.direction);
    if (denominator == 0.0) continue;
    const double t = glm::dot(n, a - ray.origin) / denominator;
    const glm::dvec3 p = ray.at(t);
    const double area = glm::dot(n, n);
    const double wa = glm::dot(glm::cross(b - p, c - p), n) / area;
    const double wb = glm::dot(glm::cross(c - p, a - p), n) / area;
    const double wc = 1.0 - wa - wb;
    const double smallest = std::min({wa, wb, wc});
    const bool nearBoundary =
        std::abs(smallest) < kEdge || std::abs(t - tMin) < kEdge || std::abs(t - tMax) < kEdge;
    if (nearBoundary && smallest > -kEdge) ambiguous = true;
    if (smallest < 0.0 || t < tMin || t > tMax) continue;
    const glm::dvec3 normal = wa * glm::dvec3(mesh.normals[mesh.indices[i]]) +
                              wb * glm::dvec3(mesh.normals[mesh.indices[i + 1]]) +
                              wc * glm::dvec3(mesh.normals[mesh.indices[i + 2]]);
    crossings.push_back({t, segment, normal, p});
  }
}

}  // namespace

std::vector<Crossing> bruteForceCrossings(const std::vector<const Mesh*>& meshes,
                                          const std::vector<bool>& drawn,
                                          const reference::PixelRay& ray, double tMin, double tMax,
                                          bool& ambiguous) {
  ambiguous = false;
  std::vector<Crossing> crossings;
  for (std::uint32_t segment = 0; segment < meshes.size(); ++segment) {
    if (segment < drawn.size() && drawn[segment] && meshes[segment] != nullptr) {
      addCrossings(*meshes[segment], segment, ray, tMin, tMax, ambiguous, crossings);
    }
  }
  std::sort(crossings.begin(), crossings.end(), [](const Crossing& l, const Crossing& r) {
    return l.t < r.t || (l.t == r.t && l.segment < r.segment);
  });
  // One crossing per surface: a ray through a shared edge or vertex meets several triangles of
  // the same segment at the same depth.
  std::vector<Crossing> unique;
  for (const Crossing& crossing : crossings) {
    const bool repeat = std::any_of(unique.begin(), unique.end(), [&](const Crossing& kept) {
      return kept.segment == crossing.segment &&
             std::abs(kept.t - crossing.t) <= 1e-9 * std::max(1.0, std::abs(crossing.t));
    });
    if (!repeat) unique.push_back(crossing);
  }
  return unique;
}

}  // namespace diaphane::test
