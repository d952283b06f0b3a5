#pragma once
// Walks a legacy VTK poly data file (.vtk) before VTK 9.1's reader sees it, because that reader
// trusts the cell arrays: a binary POLYGONS section whose point counts run past the declared size
// is read out of bounds, and so are point ids beyond the points. The
// walk follows the reader: the version line, ASCII or BINARY, DATASET POLYDATA, then FIELD,
// POINTS and the cell sections (VERTICES, LINES, POLYGONS, TRIANGLE_STRIPS; the count-prefixed
// format before version 5, OFFSETS and CONNECTIVITY from 5) up to the first POINT_DATA or
// CELL_DATA. Every section must be complete, each cell must fit its section, and every point id
// must name a point. What the walk does not model (other data sets, string arrays in a FIELD)
// is left to VTK, which refuses it or reads it safely. Throws LoadError(Malformed) naming the file.
#include <string>

namespace diaphane {

class VtkLegacyPrecheck {
 public:
  static void check(const std::string& path);
};

}  // namespace diaphane
