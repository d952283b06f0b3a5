#pragma once
// Checks done before a file reaches VTK's readers, for the damage those readers do not survive or
// do not notice: VTK 9.1's PLY reader double-frees on a header without vertex properties and reads
// faces' vertex indices unchecked (PlyFilePrecheck), its legacy reader trusts the cell arrays
// (VtkLegacyPrecheck), and its STL reader silently returns part of a truncated binary STL or
// allocates what a binary body read as text declares. Throws LoadError naming the file.
#include <string>

#include "io/mesh/MeshFormat.h"

namespace diaphane {

class MeshFilePrecheck {
 public:
  static void check(const std::string& path, MeshFormat format);
};

}  // namespace diaphane
