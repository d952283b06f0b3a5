#pragma once
// Turns stored pixel values into the int16 values of a Volume: keeps BitsStored bits,
// sign-extends signed data, applies RescaleSlope/Intercept or the Modality LUT, and clamps
// values outside int16, counting them. For 8 and 16 bit data a table of every possible stored
// bit pattern replaces the per-voxel arithmetic.
#include <cstdint>
#include <vector>

#include "io/dicom/DicomFrameHeader.h"

namespace diaphane {

class DicomValueMapper {
 public:
  DicomValueMapper(const DicomFileHeader& file, const DicomFrameHeader& frame);

  // Raw bit patterns as they come from the file (or from DCMTK's decoders).
  void mapRaw(const std::uint8_t* source, std::size_t count, std::int16_t* target);
  void mapRaw(const std::uint16_t* source, std::size_t count, std::int16_t* target);
  void mapRaw(const std::uint32_t* source, std::size_t count, std::int16_t* target);
  // Values already decoded to integers (JPEG 2000).
  void mapStored(const std::int32_t* source, std::size_t count, std::int16_t* target);

  [[nodiscard]] std::uint64_t clampedCount() const { return clamped_; }

 private:
  [[nodiscard]] std::int32_t storedFromRaw(std::uint32_t raw) const;
  [[nodiscard]] double modalityValue(std::int32_t stored) const;
  std::int16_t clampToInt16(double value);
  void buildTable(std::uint32_t patterns);

  const DicomFileHeader& file_;
  double slope_ = 1.0;
  double intercept_ = 0.0;
  bool useLut_ = false;
  std::vector<std::int16_t> table_;  // by raw bit pattern
  std::vector<std::uint8_t> tableClamped_;
  std::uint64_t clamped_ = 0;
};

}  // namespace diaphane
