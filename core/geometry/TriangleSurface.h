#pragma once
// Working form of a triangle surface during extraction: double precision positions, so that the
// smoothing and decimation steps do not accumulate float rounding. Converted to Mesh at the end.
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "model/Mesh.h"

namespace diaphane {

struct TriangleSurface {
  std::vector<glm::dvec3> positions;
  std::vector<std::uint32_t> indices;  // three per triangle, counter-clockwise from outside

  [[nodiscard]] std::size_t triangleCount() const { return indices.size() / 3; }
  // Applies an affine map; a mirroring map also swaps the winding so outside stays outside.
  void transform(const glm::dmat4& matrix);
  // Float Mesh with area-weighted vertex normals.
  [[nodiscard]] Mesh toMesh() const;
};

}  // namespace diaphane
