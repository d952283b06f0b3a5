#pragma once
// Writes a Mesh as VTK XML PolyData (.vtp, zlib-compressed, with normals), atomically.
// Coordinates are patient LPS millimetres, which is what our reader assumes for .vtp.
#include <string>

#include "model/Mesh.h"

namespace diaphane {

class MeshFileWriter {
 public:
  static void writeVtp(const Mesh& mesh, const std::string& path);
};

}  // namespace diaphane
