#pragma once
// A bounding volume hierarchy over the triangles of all segments, for the reference renderer:
// it returns every intersection along a ray (not just the nearest), which is what the node
// buffer holds on the GPU. Intersections use double precision; hits of one segment at the same
// depth (a ray through a shared edge or vertex) count once, as rasterisation's fill rule does.
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "model/Mesh.h"
#include "reference/PixelRay.h"

namespace diaphane::reference {

struct RayHit {
  double t = 0.0;
  std::uint32_t segment = 0;
  glm::dvec3 normal{0.0};  // interpolated vertex normal, not normalised
  bool onEdge = false;     // on (or within rounding of) an edge or vertex of its triangle
};

class TriangleBvh {
 public:
  // `meshes[i]` may be null (a segment without a surface).
  explicit TriangleBvh(const std::vector<const Mesh*>& meshes);

  // Appends the hits with tMin <= t <= tMax of segments whose `drawn` flag is set, sorted by t.
  void intersectAll(const PixelRay& ray, double tMin, double tMax, const std::vector<bool>& drawn,
                    std::vector<RayHit>& hits) const;
  [[nodiscard]] std::size_t triangleCount() const { return triangles_.size(); }

 private:
  struct Triangle {
    glm::dvec3 a, b, c;
    glm::dvec3 na, nb, nc;
    std::uint32_t segment;
  };
  struct Node {
    glm::dvec3 low, high;
    std::uint32_t first = 0;  // first triangle (leaf) or first child (inner)
    std::uint32_t count = 0;  // triangles in a leaf; 0 for an inner node
    std::uint32_t right = 0;  // second child of an inner node
  };

  std::uint32_t build(std::uint32_t first, std::uint32_t count);
  [[nodiscard]] static bool hitsBox(const Node& node, const glm::dvec3& origin,
                                    const glm::dvec3& inverseDirection, double tMin, double tMax);
  [[nodiscard]] static bool intersect(const Triangle& triangle, const PixelRay& ray, RayHit& hit);

  std::vector<Triangle> triangles_;
  std::vector<Node> nodes_;
};

}  // namespace diaphane::reference
