#pragma once
// One tissue of the case: its name, where it came from, and its surface mesh in patient space.
// How it is drawn (colour, opacity, visibility) is user state and lives in VisualState.
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "model/Mesh.h"
#include "model/MeshLevel.h"

namespace diaphane {

enum class SegmentSourceKind {
  MeshFile,  // a surface file (STL, PLY, VTK, VTP, OBJ, glTF)
  MaskFile,  // a binary mask volume, one structure per file
  LabelMap,  // one label value of a multi-label volume
};

struct SegmentSource {
  SegmentSourceKind kind = SegmentSourceKind::MeshFile;
  std::string path;  // absolute in memory; relative to the case file on disk
  int label = 0;     // label value for LabelMap (and the value taken as inside for masks)
  // Mesh files only: "" takes the space the file declares (LPS when silent); "LPS" or "RAS"
  // overrides it, for files such as old Slicer exports that wrote RAS without saying so.
  std::string space;
  bool operator==(const SegmentSource&) const = default;
};

struct Segment {
  std::string name;
  SegmentSource source;
  glm::vec3 defaultColor{0.8F, 0.8F, 0.8F};  // sRGB 0..1, from the terminology when known
  std::string terminologyCode;               // e.g. "SCT:78961009"
  std::shared_ptr<const Mesh> mesh;          // never null after loading
  // Coarser meshes, finest first, for the interactive frames (geometry/MeshLevels); empty for a
  // mesh that is not closed, or until they are built.
  std::vector<MeshLevel> levels;
};

}  // namespace diaphane
