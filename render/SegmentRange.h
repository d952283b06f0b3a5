#pragma once
// Where one segment's triangles lie in GpuScene's shared vertex and index buffers.
#include <QOpenGLFunctions_4_5_Core>
#include <cstdint>

#include "model/Mesh.h"

namespace diaphane::render {

struct SegmentRange {
  GLsizei indexCount = 0;
  std::uint64_t firstIndexByte = 0;
  GLint baseVertex = 0;
  Bounds bounds;  // of the mesh, patient mm
};

}  // namespace diaphane::render
