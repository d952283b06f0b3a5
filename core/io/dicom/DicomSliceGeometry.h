#pragma once
// Places the frames of one geometric series in patient space: sorts them along the slice
// normal, derives the slice step from the positions, detects gantry tilt, missing slices and
// uneven spacing, and plans the resampling onto a regular grid when needed.
#include <cstddef>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "io/dicom/DicomFrameHeader.h"
#include "model/Diagnostics.h"

namespace diaphane {

// Output slice k interpolates sorted frames `lower` and `upper` (equal when exact).
struct DicomOutputSlice {
  std::size_t lower = 0;
  std::size_t upper = 0;
  double weight = 0.0;  // of `upper`
};

class DicomSliceGeometry {
 public:
  // Throws LoadError(DuplicateSlicePosition) when two frames share a position.
  DicomSliceGeometry(const std::vector<DicomFrameHeader>& frames, Diagnostics& diagnostics);

  [[nodiscard]] glm::ivec3 dimensions() const { return dimensions_; }
  [[nodiscard]] const glm::dmat4& indexToPatient() const { return indexToPatient_; }
  // Indices into the input frames, in the order of increasing position along the normal.
  [[nodiscard]] const std::vector<std::size_t>& sortedFrames() const { return order_; }
  [[nodiscard]] const std::vector<DicomOutputSlice>& outputSlices() const { return output_; }
  [[nodiscard]] bool resampled() const { return resampled_; }

 private:
  void sortAlongNormal(const std::vector<DicomFrameHeader>& frames);
  void checkDuplicates(const std::vector<DicomFrameHeader>& frames) const;
  double planSpacing(const std::string& file, Diagnostics& diagnostics);
  void planResampling(double step);
  void buildMatrix(const std::vector<DicomFrameHeader>& frames, double step,
                   Diagnostics& diagnostics);

  glm::ivec3 dimensions_{0};
  glm::dmat4 indexToPatient_{1.0};
  std::vector<std::size_t> order_;
  std::vector<double> distances_;  // sorted frames' positions along the normal, mm
  std::vector<DicomOutputSlice> output_;
  bool resampled_ = false;
};

}  // namespace diaphane
