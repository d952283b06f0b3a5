#include "io/mesh/MeshFormat.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace diaphane {

MeshFormat MeshFormatDetector::fromPath(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".stl") return MeshFormat::Stl;
  if (ext == ".ply") return MeshFormat::Ply;
  if (ext == ".vtk") return MeshFormat::VtkLegacy;
  if (ext == ".vtp") return MeshFormat::Vtp;
  if (ext == ".obj") return MeshFormat::Obj;
  if (ext == ".gltf" || ext == ".glb") return MeshFormat::Gltf;
  return MeshFormat::Unknown;
}

}  // namespace diaphane
