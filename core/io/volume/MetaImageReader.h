#pragma once
// MetaImage (.mha with LOCAL data, .mhd with a detached data file), header parsed here
// (vtkMetaImageReader ignores TransformMatrix). MetaImage/ITK space is LPS, so no conversion.
//
// Geometry: column c of the index->patient matrix is direction(c) * ElementSpacing[c], and the
// translation is Offset (alias Position, Origin), the centre of voxel (0,0,0).
// TransformMatrix (aliases Rotation, Orientation) lists its 9 numbers so that numbers
// 3c .. 3c+2 are the direction of index axis c: ITK's MetaImageIO writes
// TransformMatrix[c * 3 + r] = GetDirection(c)[r], i.e. the transpose of ITK's direction matrix
// (whose columns are the axis directions), and reads it back the same way. In the text, "row" c
// of TransformMatrix is therefore axis c. AnatomicalOrientation and CenterOfRotation are ignored,
// as ITK does for images. ElementSpacing falls back to ElementSize.
// Data: ElementDataFile LOCAL (follows the header) or a file relative to the header; LIST and
// patterns are refused. HeaderSize skips bytes in the data file (-1: data ends the file).
// BinaryDataByteOrderMSB (or ElementByteOrderMSB) gives the byte order; CompressedData = True
// means zlib, with CompressedDataSize if present. ElementNumberOfChannels > 1 and NDims 4 keep the
// first channel / volume with an UnsupportedPixelData warning. Modality MET_MOD_CT sets
// VolumeInfo.modality "CT"; valueUnit stays "" (nothing in the file says the values are HU).
#include <string>

#include "io/LoadOptions.h"
#include "model/Diagnostics.h"
#include "model/Volume.h"

namespace diaphane {

class MetaImageReader {
 public:
  static Volume read(const std::string& path, Diagnostics& diagnostics,
                     const LoadOptions& options = {});
};

}  // namespace diaphane
