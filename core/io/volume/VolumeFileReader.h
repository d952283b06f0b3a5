#pragma once
// Reads a volume file into a Volume (int16, index->patient LPS millimetres).
//
// Formats: NIfTI (.nii, .nii.gz), NRRD (.nrrd, .nhdr, .seg.nrrd), MetaImage (.mha, .mhd) and
// VTK XML image data (.vti); chosen by extension, then by content sniffing. Each format's
// conventions (coordinate system, scaling, multi-component data) are documented in its reader
// header: NiftiReader.h, NrrdReader.h, MetaImageReader.h, VtiReader.h.
//
// Failures throw LoadError naming the file (FileNotFound, UnknownFormat, Malformed, Truncated,
// SizeOverBudget, UnsupportedPixelData, DecodeFailed, DecompressionLimit, Cancelled); every size
// a file declares is checked against MemoryBudget and the bytes present before allocating.
// Warnings (ValuesClamped, GeometryMismatch, UnsupportedPixelData for dropped volumes or
// components) go to `diagnostics`.
#include <string>
#include <vector>

#include "io/LoadOptions.h"
#include "model/Diagnostics.h"
#include "model/LabelDescription.h"
#include "model/Volume.h"

namespace diaphane {

class VolumeFileReader {
 public:
  static Volume read(const std::string& path, Diagnostics& diagnostics,
                     const LoadOptions& options = {});
  // By extension, else by the first bytes of the file; never throws.
  static bool canRead(const std::string& path);
  // Segment names, colours and label values of a .seg.nrrd (Segment<N>_* fields); empty for
  // other files. Segments on a layer other than 0 are left out with a warning, because read()
  // returns layer 0 only.
  static std::vector<LabelDescription> readLabelDescriptions(const std::string& path,
                                                             Diagnostics& diagnostics);
};

}  // namespace diaphane
