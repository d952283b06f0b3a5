#pragma once
// A triangle mesh in patient LPS millimetres, with one normal per vertex. Triangles are
// counter-clockwise seen from outside for closed surfaces.
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace diaphane {

struct Bounds {
  glm::dvec3 min{0.0};
  glm::dvec3 max{0.0};
  bool empty = true;
  void extend(const glm::dvec3& point);
};

class Mesh {
 public:
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;      // same length as positions
  std::vector<std::uint32_t> indices;  // three per triangle

  [[nodiscard]] std::size_t triangleCount() const { return indices.size() / 3; }
  [[nodiscard]] Bounds bounds() const;
  // Area-weighted vertex normals from the triangles, oriented by the winding.
  void computeNormals();
  // Applies an affine transform to positions and its inverse transpose to normals.
  void transform(const glm::dmat4& matrix);
  // Enclosed volume (divergence theorem) and surface area, in mm^3 and mm^2.
  [[nodiscard]] double signedVolume() const;
  [[nodiscard]] double surfaceArea() const;
};

}  // namespace diaphane
