#pragma once
// Checks done before a file reaches VTK's readers, for the damage those readers do not survive or
// do not notice: VTK 9.1's PLY reader double-frees on a header without vertex properties, and
// its STL reader silently returns part of a truncated binary STL; a binary STL, PLY or legacy VTK
// header declaring more points than the file holds is refused as Truncated before VTK allocates
// them. Throws LoadError naming the file.
#include <string>

#include "io/mesh/MeshFormat.h"

namespace diaphane {

class MeshFilePrecheck {
 public:
  static void check(const std::string& path, MeshFormat format);
};

}  // namespace diaphane
