#pragma once
// Walks a PLY file before VTK 9.1's PLY reader sees it, because that reader trusts the file: a
// face naming a vertex beyond the vertex count is read out of bounds (found by fuzz_mesh_ply), an
// ASCII line with fewer words than its properties is read past its end (words split and numbers
// read as VTK does, so that both count the same words), and an unknown property type ends the
// process. The header must be complete, name a vertex element with x, y, z and
// known property types, every element at least one property, and a face element a vertex_indices
// list (otherwise VTK frees memory it does not own); header lines must be plain text and be format, element, property, comment or
// obj_info lines (VTK leaks on others). The body must hold every element it declares,
// and every index of a face's vertex_indices list must name a vertex. Throws LoadError(Malformed) naming
// the file and the problem.
#include <string>

namespace diaphane {

class PlyFilePrecheck {
 public:
  static void check(const std::string& path);
};

}  // namespace diaphane
