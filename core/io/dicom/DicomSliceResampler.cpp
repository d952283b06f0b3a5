#include "io/dicom/DicomSliceResampler.h"

#include <cmath>

namespace diaphane {

std::vector<std::int16_t> DicomSliceResampler::resample(std::span<const std::int16_t> sorted,
                                                        std::size_t sliceSize,
                                                        const std::vector<DicomOutputSlice>& plan) {
  std::vector<std::int16_t> voxels(sliceSize * plan.size());
  for (std::size_t k = 0; k < plan.size(); ++k) {
    const DicomOutputSlice& slice = plan[k];
    const std::int16_t* lower = sorted.data() + slice.lower * sliceSize;
    const std::int16_t* upper = sorted.data() + slice.upper * sliceSize;
    std::int16_t* target = voxels.data() + k * sliceSize;
    const double weight = slice.weight;
    for (std::size_t index = 0; index < sliceSize; ++index) {
      const double value = (1.0 - weight) * lower[index] + weight * upper[index];
      // Between two int16 values, so the rounded result is an int16 too.
      target[index] = static_cast<std::int16_t>(std::lround(value));
    }
  }
  return voxels;
}

}  // namespace diaphane
