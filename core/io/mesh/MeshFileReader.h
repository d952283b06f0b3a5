#pragma once
// Reads a surface mesh file into a Mesh in patient LPS millimetres, triangulated, with normals.
//
// Formats (by extension): STL, PLY, legacy VTK (.vtk) and VTK XML poly data (.vtp) through VTK's
// readers (Assimp 5.2.5 has unfixed PLY bugs); OBJ, glTF and GLB through Assimp.
// Coordinates: LPS unless the file's header says "SPACE=RAS" (as 3D Slicer writes in the STL
// header, PLY and legacy VTK comments/header and VTP); options.space overrides that, because
// Slicer before 4.11 wrote RAS without saying so (see declaredSpace()).
// glTF is metres with +Y up and +Z forward (the model faces +Z, +X is its left). It maps to
// LPS as x_L = x, y_P = -z, z_S = y (a rotation: up -> superior, forward -> anterior, left ->
// left) and is scaled by 1000 to millimetres; warnings MeshUnits and MeshCoordinateSystem say so.
// Polygons and strips are triangulated; missing normals are computed (warning
// MeshNormalsComputed). Failures throw LoadError naming the file: FileNotFound, UnknownFormat,
// Malformed (also for truncated files), SizeOverBudget, MeshEmpty. VTK's own error output is
// captured, never printed.
#include <string>

#include "model/Diagnostics.h"
#include "model/Mesh.h"

namespace diaphane {

enum class MeshSpace { FromFile, Lps, Ras };  // FromFile: LPS unless the header says SPACE=RAS
struct MeshReadOptions {
  MeshSpace space = MeshSpace::FromFile;
};

class MeshFileReader {
 public:
  static Mesh read(const std::string& path, Diagnostics& diagnostics,
                   const MeshReadOptions& options = {});
  // By extension; never throws.
  static bool canRead(const std::string& path);
  // Which space the file declares (for showing and overriding in the UI): Lps, Ras, or FromFile
  // when it says nothing. Reads only the start of the file; never throws.
  static MeshSpace declaredSpace(const std::string& path);
};

}  // namespace diaphane
