#pragma once
// Builds the regular slices planned by DicomSliceGeometry from the decoded frames, linearly
// interpolating between the two neighbouring frames along the normal.
#include <cstdint>
#include <span>
#include <vector>

#include "io/dicom/DicomSliceGeometry.h"

namespace diaphane {

class DicomSliceResampler {
 public:
  // `sorted` holds the decoded frames in sorted order, `sliceSize` values each.
  static std::vector<std::int16_t> resample(std::span<const std::int16_t> sorted,
                                            std::size_t sliceSize,
                                            const std::vector<DicomOutputSlice>& plan);
};

}  // namespace diaphane
