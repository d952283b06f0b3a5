#pragma once
// Distances to a triangle surface, through a uniform grid of its triangles: the exact distance
// from a point to the nearest point of the surface, and the largest distance between two
// surfaces (a sampled Hausdorff distance), which measures how far a mesh level of detail lies
// from the full mesh (geometry/MeshLevels).
#include <cstdint>
#include <glm/glm.hpp>
#include <utility>
#include <vector>

#include "model/Mesh.h"

namespace diaphane {

class SurfaceDistance {
 public:
  // Indexes a copy of the triangles of `surface` (positions in double precision).
  explicit SurfaceDistance(const Mesh& surface);

  // The distance from `point` to the nearest point of the surface; infinity for a surface
  // without triangles (or one with a coordinate that is not finite) and for such a point. With
  // `enough`, the search stops at the first triangle within that distance, and returns a
  // distance no greater than `enough` without looking for the nearest (what a largest distance
  // needs: most points then cost one triangle).
  [[nodiscard]] double to(const glm::dvec3& point, double enough = 0.0) const;

  // The largest distance between the surfaces of `a` and `b`, both ways: from every vertex of
  // each to the other's surface, and from the edge midpoints and centroids of the triangles of
  // the coarser one (fewer triangles), whose interiors its vertices alone would not sample.
  [[nodiscard]] static double between(const Mesh& a, const Mesh& b);
  // The same with the surfaces' distances already indexed (`toA` of `a`, `toB` of `b`), for one
  // mesh measured against several.
  [[nodiscard]] static double between(const Mesh& a, const SurfaceDistance& toA, const Mesh& b,
                                      const SurfaceDistance& toB);

 private:
  struct Triangle {
    glm::dvec3 a, b, c;
  };

  void placeGrid(const Bounds& bounds);
  void enlargeCells(const Bounds& bounds, double factor);
  [[nodiscard]] double cellCount() const;
  // How many entries the cell lists would hold at this cell size.
  [[nodiscard]] std::uint64_t listedEntries() const;
  [[nodiscard]] std::pair<glm::ivec3, glm::ivec3> cellRangeOf(const Triangle& triangle) const;
  template <typename Visit>
  void forEachCellOf(const Triangle& triangle, const Visit& visit) const;
  void fillCells();
  [[nodiscard]] glm::ivec3 cellOf(const glm::dvec3& point) const;
  [[nodiscard]] std::size_t cellIndex(const glm::ivec3& cell) const;
  // The nearest distance among the triangles listed in the cells on the shell `ring` cells away
  // from `centre` (the cube's surface), lowered into `nearest`; it stops once `nearest` is at
  // most `enough`.
  void searchShell(const glm::dvec3& point, const glm::ivec3& centre, int ring, double enough,
                   double& nearest) const;
  // The distance from `point` to the part of space outside the cells within `ring` of its cell.
  [[nodiscard]] double distanceBeyond(const glm::dvec3& point, const glm::ivec3& centre,
                                      int ring) const;

  std::vector<Triangle> triangles_;
  glm::dvec3 origin_{0.0};
  double cellSize_ = 1.0;
  glm::ivec3 cells_{0};
  std::vector<std::uint32_t> cellStart_;  // per cell, into cellTriangles_ (one past: the end)
  std::vector<std::uint32_t> cellTriangles_;
};

}  // namespace diaphane
