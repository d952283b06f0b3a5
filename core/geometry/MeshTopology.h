#pragma once
// Edge-based checks of a triangle mesh: is it closed (every edge shared by exactly two
// triangles) and consistently oriented (each shared edge is traversed once in each direction).
// Used by the extraction pipeline's tests and by anyone validating imported meshes.
#include <cstdint>
#include <span>
#include <vector>

#include "model/Mesh.h"

namespace diaphane {

struct TopologyReport {
  std::size_t edges = 0;
  std::size_t boundaryEdges = 0;        // used by one triangle
  std::size_t nonManifoldEdges = 0;     // used by three or more
  std::size_t misorientedEdges = 0;     // two triangles traversing it the same way
  std::size_t degenerateTriangles = 0;  // repeated vertex index

  [[nodiscard]] bool watertight() const {
    return edges > 0 && boundaryEdges == 0 && nonManifoldEdges == 0 && degenerateTriangles == 0;
  }
  [[nodiscard]] bool consistentlyOriented() const { return misorientedEdges == 0; }
};

class MeshTopology {
 public:
  static TopologyReport analyse(std::span<const std::uint32_t> indices);
  static TopologyReport analyse(const Mesh& mesh) { return analyse(mesh.indices); }
  // Number of connected components (through shared vertices).
  static std::size_t componentCount(std::span<const std::uint32_t> indices,
                                    std::size_t vertexCount);
  // Component number (0, 1, ...) of every vertex; unused vertices get their own.
  static std::vector<std::uint32_t> componentLabels(std::span<const std::uint32_t> indices,
                                                    std::size_t vertexCount);
};

}  // namespace diaphane
