#include "geometry/TriangleSurface.h"

#include <utility>

namespace diaphane {

void TriangleSurface::transform(const glm::dmat4& matrix) {
  for (auto& p : positions) p = glm::dvec3(matrix * glm::dvec4(p, 1.0));
  if (glm::determinant(glm::dmat3(matrix)) < 0.0) {
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3)
      std::swap(indices[t + 1], indices[t + 2]);
  }
}

Mesh TriangleSurface::toMesh() const {
  Mesh mesh;
  mesh.positions.reserve(positions.size());
  for (const auto& p : positions) mesh.positions.emplace_back(p);
  mesh.indices = indices;
  mesh.computeNormals();
  return mesh;
}

}  // namespace diaphane
