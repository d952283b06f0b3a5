#include "io/dicom/DicomValueMapper.h"

#include <cmath>
#include <limits>

namespace diaphane {

DicomValueMapper::DicomValueMapper(const DicomFileHeader& file, const DicomFrameHeader& frame)
    : file_(file) {
  // DICOM applies either a rescale or a Modality LUT; a rescale wins when both are present.
  useLut_ = !frame.hasRescale && !file.modalityLut.values.empty();
  slope_ = frame.rescaleSlope;
  intercept_ = frame.rescaleIntercept;
}

std::int32_t DicomValueMapper::storedFromRaw(std::uint32_t raw) const {
  // BitsStored bits end at HighBit; the bits above may carry overlays or garbage.
  const int shift = file_.highBit + 1 - file_.bitsStored;
  const std::uint64_t mask = (std::uint64_t{1} << file_.bitsStored) - 1;
  const std::uint64_t value = (static_cast<std::uint64_t>(raw) >> shift) & mask;
  if (file_.pixelRepresentation == 1 && (value >> (file_.bitsStored - 1)) != 0) {
    return static_cast<std::int32_t>(static_cast<std::int64_t>(value) -
                                     (std::int64_t{1} << file_.bitsStored));
  }
  return static_cast<std::int32_t>(value);
}

double DicomValueMapper::modalityValue(std::int32_t stored) const {
  if (!useLut_) return slope_ * static_cast<double>(stored) + intercept_;
  const auto& lut = file_.modalityLut;
  std::int32_t first = lut.firstStoredValue;
  // For signed images the descriptor's first value is a 16-bit two's complement number.
  if (file_.pixelRepresentation == 1 && first > 32767) first -= 65536;
  const std::int64_t index = static_cast<std::int64_t>(stored) - first;
  const auto last = static_cast<std::int64_t>(lut.values.size()) - 1;
  const std::int64_t clampedIndex = index < 0 ? 0 : (index > last ? last : index);
  return static_cast<double>(lut.values[static_cast<std::size_t>(clampedIndex)]);
}

std::int16_t DicomValueMapper::clampToInt16(double value) {
  constexpr double low = std::numeric_limits<std::int16_t>::min();
  constexpr double high = std::numeric_limits<std::int16_t>::max();
  const double rounded = std::round(value);
  if (rounded < low || rounded > high || std::isnan(rounded)) {
    ++clamped_;
    return static_cast<std::int16_t>(rounded > high ? high : low);
  }
  return static_cast<std::int16_t>(rounded);
}

void DicomValueMapper::buildTable(std::uint32_t patterns) {
  if (table_.size() == patterns) return;
  table_.resize(patterns);
  tableClamped_.resize(patterns);
  const std::uint64_t before = clamped_;
  for (std::uint32_t raw = 0; raw < patterns; ++raw) {
    const std::uint64_t count = clamped_;
    table_[raw] = clampToInt16(modalityValue(storedFromRaw(raw)));
    tableClamped_[raw] = clamped_ != count ? 1 : 0;
  }
  clamped_ = before;  // only voxels that really hold a clamped value count
}

void DicomValueMapper::mapRaw(const std::uint8_t* source, std::size_t count, std::int16_t* target) {
  buildTable(256);
  for (std::size_t index = 0; index < count; ++index) {
    target[index] = table_[source[index]];
    clamped_ += tableClamped_[source[index]];
  }
}

void DicomValueMapper::mapRaw(const std::uint16_t* source, std::size_t count,
                              std::int16_t* target) {
  buildTable(65536);
  for (std::size_t index = 0; index < count; ++index) {
    target[index] = table_[source[index]];
    clamped_ += tableClamped_[source[index]];
  }
}

void DicomValueMapper::mapRaw(const std::uint32_t* source, std::size_t count,
                              std::int16_t* target) {
  for (std::size_t index = 0; index < count; ++index) {
    target[index] = clampToInt16(modalityValue(storedFromRaw(source[index])));
  }
}

void DicomValueMapper::mapStored(const std::int32_t* source, std::size_t count,
                                 std::int16_t* target) {
  for (std::size_t index = 0; index < count; ++index) {
    target[index] = clampToInt16(modalityValue(source[index]));
  }
}

}  // namespace diaphane
