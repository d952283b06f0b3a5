#pragma once
// OBJ, glTF and GLB through Assimp: all meshes of the scene merged, node transforms applied,
// polygons triangulated, in the file's coordinates and units.
#include <string>

#include "model/Mesh.h"

namespace diaphane {

class AssimpMeshImporter {
 public:
  // Normals are kept only when every mesh has them (else empty).
  static Mesh import(const std::string& path);
};

}  // namespace diaphane
