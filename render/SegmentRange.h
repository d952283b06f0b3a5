#pragma once
// Where one segment's triangles lie in GpuScene's shared vertex and index buffers: the full
// mesh first, then its coarser levels (model/MeshLevel), each with its measured error.
#include <QOpenGLFunctions_4_5_Core>
#include <cstdint>
#include <vector>

#include "model/Mesh.h"

namespace diaphane::render {

struct MeshRange {
  GLsizei indexCount = 0;
  std::uint64_t firstIndexByte = 0;
  GLint baseVertex = 0;
  double errorMm = 0.0;  // how far from the full mesh's surface; 0 for the full mesh
};

struct SegmentRange {
  std::vector<MeshRange> levels;  // [0]: the full mesh; empty without a mesh
  Bounds bounds;                  // of the mesh, patient mm

  [[nodiscard]] GLsizei indexCount() const {
    return levels.empty() ? 0 : levels.front().indexCount;
  }
};

}  // namespace diaphane::render
