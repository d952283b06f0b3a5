#pragma once
// STL, PLY, legacy VTK and VTP through VTK's readers, triangulated, in the file's coordinates.
// VTK reports trouble through vtkErrorMacro; an observer on each reader turns it into a
// LoadError, and a silent vtkOutputWindow keeps it off the terminal.
#include <string>

#include "io/mesh/MeshFormat.h"
#include "model/Diagnostics.h"
#include "model/Mesh.h"

namespace diaphane {

class VtkMeshImporter {
 public:
  // Positions, triangles, and the file's point normals when it has them (else normals empty).
  // A partly readable file gives what could be read plus a Malformed warning.
  static Mesh import(const std::string& path, MeshFormat format, Diagnostics& diagnostics);
};

}  // namespace diaphane
