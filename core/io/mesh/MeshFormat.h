#pragma once
// Mesh file formats known by extension, shared by the mesh readers.
#include <string>

namespace diaphane {

enum class MeshFormat { Unknown, Stl, Ply, VtkLegacy, Vtp, Obj, Gltf };

class MeshFormatDetector {
 public:
  static MeshFormat fromPath(const std::string& path);
};

}  // namespace diaphane
