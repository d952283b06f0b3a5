#pragma once
// A loaded case: the image volume in patient space, the segments, and the user's visual state.
#include <memory>
#include <string>
#include <vector>

#include "model/Segment.h"
#include "model/VisualState.h"
#include "model/Volume.h"

namespace diaphane {

struct VolumeSource {
  std::string path;       // file or DICOM folder; absolute in memory
  std::string seriesUid;  // which series of a DICOM folder, empty for the first/only one
  bool operator==(const VolumeSource&) const = default;
};

class Case {
 public:
  std::string name;
  VolumeSource volumeSource;
  std::shared_ptr<const Volume> volume;  // null for a meshes-only case
  std::vector<Segment> segments;
  VisualState visualState;

  // Makes visualState.segments match `segments`, taking each new one's default colour.
  void syncAppearances();
  // The volume's box (whole voxels) and every mesh, in patient space: what cameras frame.
  [[nodiscard]] Bounds sceneBounds() const;
};

}  // namespace diaphane
