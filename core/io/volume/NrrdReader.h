#pragma once
// NRRD images (.nrrd with attached data, .nhdr with a detached data file, .seg.nrrd), header
// parsed here (vtkNrrdReader ignores orientation).
//
// Geometry: "space directions" give the index axes; an axis whose direction is "none" (the
// component or layer axis of a multi-component image or a .seg.nrrd) is non-spatial, and only its
// first element is read, with an UnsupportedPixelData warning when it holds more than one.
// Without space directions, "kinds" tell non-spatial axes (anything but domain/space) and
// "spacings" the spacing, with a GeometryMismatch warning (no orientation). "space" is converted
// to LPS (right-anterior-superior flips x and y, etc.); scanner-xyz and 3D-*-handed spaces have
// no anatomical meaning and are taken as LPS with a GeometryMismatch warning. "space origin" is
// the centre of voxel (0,0,0).
// Encodings: raw, gzip and ascii. "line skip" applies to the data file, "byte skip" to the
// (decompressed) data; byte skip -1 (raw only) means the data ends the file. Detached data files
// are relative to the header's folder; "data file: LIST" and file-name patterns are refused.
// Values are rounded and clamped to int16 (ValuesClamped warning); valueUnit is "".
#include <string>
#include <vector>

#include "io/LoadOptions.h"
#include "model/Diagnostics.h"
#include "model/LabelDescription.h"
#include "model/Volume.h"

namespace diaphane {

class NrrdReader {
 public:
  static Volume read(const std::string& path, Diagnostics& diagnostics,
                     const LoadOptions& options = {});
  // Segment<N>_Name / _Color / _LabelValue / _Layer / _Terminology of a .seg.nrrd, ordered by N.
  // Segments with a layer other than 0 are left out with an UnsupportedPixelData warning, since
  // read() returns layer 0 only. Without _LabelValue a segment has value N + 1 and layer N (the
  // pre-2020 one-segment-per-layer format).
  static std::vector<LabelDescription> readLabelDescriptions(const std::string& path,
                                                             Diagnostics& diagnostics);
};

}  // namespace diaphane
