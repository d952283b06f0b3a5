#include "reference/TriangleBvh.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace diaphane::reference {
namespace {

constexpr std::uint32_t kLeafSize = 4;
// Edges are inclusive by this much (barycentric): a ray exactly through a shared edge must hit at
// least one of the two triangles, and rounding can put it just outside both. The duplicates are
// merged below.
constexpr double kEdgeTolerance = 1e-10;

glm::dvec3 centroid(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  return (a + b + c) / 3.0;
}

// Barycentric distance from an edge within which a hit counts as on the edge.
constexpr double kOnEdge = 1e-7;

// Two hits of one segment at the same depth, both on an edge of their triangles, are one
// crossing through a shared edge or vertex: rasterisation's fill rule makes one fragment of it.
// Hits inside two overlapping triangles (a folded or duplicated face) stay two, as on the GPU.
bool sameCrossing(const RayHit& a, const RayHit& b) {
  return a.segment == b.segment && a.onEdge && b.onEdge &&
         std::abs(a.t - b.t) <= 1e-9 * std::max(1.0, std::abs(a.t));
}

}  // namespace

TriangleBvh::TriangleBvh(const std::vector<const Mesh*>& meshes) {
  for (std::uint32_t segment = 0; segment < meshes.size(); ++segment) {
    const Mesh* mesh = meshes[segment];
    if (mesh == nullptr) continue;
    for (std::size_t t = 0; t + 2 < mesh->indices.size(); t += 3) {
      const auto v = [&](std::size_t corner) { return mesh->indices[t + corner]; };
      triangles_.push_back({glm::dvec3(mesh->positions[v(0)]), glm::dvec3(mesh->positions[v(1)]),
                            glm::dvec3(mesh->positions[v(2)]), glm::dvec3(mesh->normals[v(0)]),
                            glm::dvec3(mesh->normals[v(1)]), glm::dvec3(mesh->normals[v(2)]),
                            segment});
    }
  }
  nodes_.reserve(2 * triangles_.size() / kLeafSize + 1);
  if (!triangles_.empty()) build(0, static_cast<std::uint32_t>(triangles_.size()));
}

std::uint32_t TriangleBvh::build(std::uint32_t first, std::uint32_t count) {
  const auto index = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back({});
  Node node{glm::dvec3(std::numeric_limits<double>::infinity()),
            glm::dvec3(-std::numeric_limits<double>::infinity()), first, count};
  glm::dvec3 centreLow = node.low;
  glm::dvec3 centreHigh = node.high;
  for (std::uint32_t i = first; i < first + count; ++i) {
    const Triangle& triangle = triangles_[i];
    for (const glm::dvec3& corner : {triangle.a, triangle.b, triangle.c}) {
      node.low = glm::min(node.low, corner);
      node.high = glm::max(node.high, corner);
    }
    const glm::dvec3 centre = centroid(triangle.a, triangle.b, triangle.c);
    centreLow = glm::min(centreLow, centre);
    centreHigh = glm::max(centreHigh, centre);
  }
  if (count > kLeafSize) {
    const glm::dvec3 extent = centreHigh - centreLow;
    const int axis =
        extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
    const auto begin = triangles_.begin() + first;
    const std::uint32_t half = count / 2;
    std::nth_element(begin, begin + half, begin + count,
                     [axis](const Triangle& l, const Triangle& r) {
                       return centroid(l.a, l.b, l.c)[axis] < centroid(r.a, r.b, r.c)[axis];
                     });
    const std::uint32_t left = build(first, half);
    node.right = build(first + half, count - half);
    node.first = left;
    node.count = 0;
  }
  nodes_[index] = node;
  return index;
}

bool TriangleBvh::hitsBox(const Node& node, const glm::dvec3& origin,
                          const glm::dvec3& inverseDirection, double tMin, double tMax) {
  for (int axis = 0; axis < 3; ++axis) {
    double a = (node.low[axis] - origin[axis]) * inverseDirection[axis];
    double b = (node.high[axis] - origin[axis]) * inverseDirection[axis];
    if (std::isnan(a) || std::isnan(b)) continue;  // parallel ray on the slab's boundary
    if (a > b) std::swap(a, b);
    tMin = std::max(tMin, a);
    tMax = std::min(tMax, b);
  }
  return tMin <= tMax;
}

// Moller-Trumbore in double; edges are inclusive (with a margin), and duplicates are merged by
// the caller.
bool TriangleBvh::intersect(const Triangle& triangle, const PixelRay& ray, RayHit& hit) {
  const glm::dvec3 edge1 = triangle.b - triangle.a;
  const glm::dvec3 edge2 = triangle.c - triangle.a;
  const glm::dvec3 p = glm::cross(ray.direction, edge2);
  const double determinant = glm::dot(edge1, p);
  if (determinant == 0.0) return false;  // the ray lies in the triangle's plane: no fragment
  const double inverse = 1.0 / determinant;
  const glm::dvec3 s = ray.origin - triangle.a;
  const double u = glm::dot(s, p) * inverse;
  if (u < -kEdgeTolerance || u > 1.0 + kEdgeTolerance) return false;
  const glm::dvec3 q = glm::cross(s, edge1);
  const double v = glm::dot(ray.direction, q) * inverse;
  if (v < -kEdgeTolerance || u + v > 1.0 + kEdgeTolerance) return false;
  hit.t = glm::dot(edge2, q) * inverse;
  hit.segment = triangle.segment;
  hit.normal = (1.0 - u - v) * triangle.na + u * triangle.nb + v * triangle.nc;
  hit.onEdge = std::min({u, v, 1.0 - u - v}) <= kOnEdge;
  return true;
}

void TriangleBvh::intersectAll(const PixelRay& ray, double tMin, double tMax,
                               const std::vector<bool>& drawn, std::vector<RayHit>& hits) const {
  if (nodes_.empty()) return;
  const std::size_t firstNew = hits.size();
  const glm::dvec3 inverseDirection = 1.0 / ray.direction;
  std::vector<std::uint32_t> stack{0};
  while (!stack.empty()) {
    const Node& node = nodes_[stack.back()];
    stack.pop_back();
    if (!hitsBox(node, ray.origin, inverseDirection, tMin, tMax)) continue;
    if (node.count == 0) {
      stack.push_back(node.first);
      stack.push_back(node.right);
      continue;
    }
    for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
      const Triangle& triangle = triangles_[i];
      if (triangle.segment >= drawn.size() || !drawn[triangle.segment]) continue;
      RayHit hit;
      if (intersect(triangle, ray, hit) && hit.t >= tMin && hit.t <= tMax) hits.push_back(hit);
    }
  }
  // Merge duplicates within each segment first: sorted by depth alone, the hits of another
  // segment at (nearly) the same depth, as on a face two segments share, would sit between them.
  const auto begin = [&] { return hits.begin() + static_cast<std::ptrdiff_t>(firstNew); };
  std::sort(begin(), hits.end(), [](const RayHit& a, const RayHit& b) {
    return a.segment < b.segment || (a.segment == b.segment && a.t < b.t);
  });
  hits.erase(std::unique(begin(), hits.end(), sameCrossing), hits.end());
  std::sort(begin(), hits.end(), [](const RayHit& a, const RayHit& b) {
    return a.t < b.t || (a.t == b.t && a.segment < b.segment);
  });
}

}  // namespace diaphane::reference
