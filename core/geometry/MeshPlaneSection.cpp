#include "geometry/MeshPlaneSection.h"

#include <algorithm>
#include <array>

namespace diaphane {

namespace {

// The crossing of edge a-b, with signed distances of opposite "sides" (on-plane counts as +).
glm::dvec3 crossing(const glm::dvec3& a, double da, const glm::dvec3& b, double db) {
  // Interpolate from the negative end so both triangles of an edge compute the same point.
  if (da >= 0.0) return crossing(b, db, a, da);
  if (db == 0.0) return b;  // exactly the on-plane vertex, not a rounded neighbour of it
  const double t = da / (da - db);
  return a + (b - a) * t;
}

}  // namespace

bool MeshPlaneSection::planeMisses(const Bounds& box, const SlicePlane& plane) {
  if (box.empty) return true;
  const glm::dvec3& n = plane.normal();
  // The box's extreme signed distances along the normal.
  const glm::dvec3 low =
      glm::mix(box.max, box.min, glm::dvec3(glm::greaterThanEqual(n, glm::dvec3(0.0))));
  const glm::dvec3 high =
      glm::mix(box.min, box.max, glm::dvec3(glm::greaterThanEqual(n, glm::dvec3(0.0))));
  return plane.signedDistance(high) < 0.0 || plane.signedDistance(low) >= 0.0;
}

std::vector<MeshPlaneSection::Segment> MeshPlaneSection::compute(const Mesh& mesh,
                                                                 const SlicePlane& plane,
                                                                 const Bounds* meshBounds) {
  std::vector<Segment> segments;
  if (planeMisses(meshBounds != nullptr ? *meshBounds : mesh.bounds(), plane)) return segments;
  std::vector<double> distance(mesh.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    distance[v] = plane.signedDistance(glm::dvec3(mesh.positions[v]));
  }
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::array<std::uint32_t, 3> corner{mesh.indices[t], mesh.indices[t + 1],
                                              mesh.indices[t + 2]};
    const std::array<double, 3> d{distance[corner[0]], distance[corner[1]], distance[corner[2]]};
    const int positives = (d[0] >= 0.0) + (d[1] >= 0.0) + (d[2] >= 0.0);
    if (positives == 0 || positives == 3) continue;  // the quick test: all on one side
    std::array<glm::dvec2, 2> ends;
    std::size_t found = 0;
    for (std::size_t e = 0; e < 3; ++e) {
      const std::size_t f = (e + 1) % 3;
      if ((d[e] >= 0.0) == (d[f] >= 0.0)) continue;
      ends[found++] = plane.toPlane(crossing(glm::dvec3(mesh.positions[corner[e]]), d[e],
                                             glm::dvec3(mesh.positions[corner[f]]), d[f]));
    }
    if (ends[0] != ends[1]) segments.push_back({ends[0], ends[1]});
  }
  return segments;
}

}  // namespace diaphane
