#pragma once
// Walks a PLY file before VTK 9.1's PLY reader sees it, because that reader trusts the file
// (each rule below stops a crash, leak or out-of-bounds read of that reader; see
// docs/fuzzing.md). Lines are split into words and numbers read as VTK does, so that both count
// the same words. The header must be complete, its lines plain text and only format, element,
// property, comment or obj_info lines; it must have known property types, every element at least
// one property, exactly one vertex and one face element before any other (VTK reads only those
// two, from wherever the file is), a vertex element with x, y, z and no list property, and a
// face element with a vertex_indices list. The body must hold every element it declares, every
// ASCII line must end with a newline and hold the words its properties need, and every index of
// a face's vertex_indices list must name a vertex. Throws LoadError(Malformed) naming the file
// and the problem.
#include <string>

namespace diaphane {

class PlyFilePrecheck {
 public:
  static void check(const std::string& path);
};

}  // namespace diaphane
