#pragma once
// NIfTI-1 and NIfTI-2 single-file images (.nii, .nii.gz), header parsed here.
//
// Geometry: sform when sform_code > 0, else qform when qform_code > 0 (quaternion, qfac from
// pixdim[0]), else the Analyze fallback diag(pixdim) with a GeometryMismatch warning. NIfTI is
// RAS; the first two rows are negated to give LPS. Values are scaled by scl_slope/scl_inter
// (slope 0 or non-finite: no scaling), rounded and clamped to int16 (ValuesClamped warning).
// Images with more than three dimensions (time, vector components) keep the first 3D volume,
// with an UnsupportedPixelData warning. Both byte orders are read. Complex and RGB data are
// refused (UnsupportedPixelData). Two-file .hdr/.img pairs are refused (Malformed).
#include <string>

#include "io/LoadOptions.h"
#include "model/Diagnostics.h"
#include "model/Volume.h"

namespace diaphane {

class NiftiReader {
 public:
  static Volume read(const std::string& path, Diagnostics& diagnostics,
                     const LoadOptions& options = {});
  // True when the (decompressed) bytes start with a NIfTI-1 or NIfTI-2 header.
  [[nodiscard]] static bool looksLikeNifti(const unsigned char* bytes, std::size_t size);
};

}  // namespace diaphane
