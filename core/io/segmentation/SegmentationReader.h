#pragma once
// Imports a segmentation as segments with surface meshes in patient LPS mm:
// - a label-map volume (.nii, .nii.gz, .nrrd, .seg.nrrd, .mha, ...): one segment per non-zero
//   label value present;
// - a folder with one binary mask per structure (TotalSegmentator: <name>.nii.gz each; other
//   files such as statistics.json are ignored): one segment per non-empty mask.
// Names: .seg.nrrd segment names, else a sidecar "<file stem>.json" ({"1": "liver", ...}), else
// TotalSegmentator v2 names when every value is one of its labels, else "Label N"; mask files are
// named by their file name. Colours: the .seg.nrrd colour, else the SNOMED terminology's
// recommended colour, else a stable colour of the name. Empty masks are skipped with an Info
// diagnostic SegmentEmpty. Meshes come from SurfaceExtractor, one job per structure spread over
// options.threadCount() threads; options.report() gets progress and may cancel.
#include <string>
#include <vector>

#include "geometry/SurfaceExtractor.h"
#include "io/LoadOptions.h"
#include "model/Diagnostics.h"
#include "model/Segment.h"

namespace diaphane {

class SegmentationReader {
 public:
  static std::vector<Segment> read(const std::string& path, Diagnostics& diagnostics,
                                   const LoadOptions& options = {},
                                   const SurfaceOptions& surface = {});
  // A mask folder, a .seg.nrrd, or a volume file whose name hints at labels (label, seg, mask).
  static bool looksLikeSegmentation(const std::string& path);
  // File name without its (possibly double) volume extension: "liver.nii.gz" -> "liver".
  static std::string structureName(const std::string& path);
};

}  // namespace diaphane
