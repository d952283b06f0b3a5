#pragma once
// Decodes one greyscale JPEG 2000 frame (raw codestream or JP2 boxes, Part 1 or HTJ2K) with
// OpenJPEG, because the free DCMTK has no JPEG 2000 codec.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace diaphane {

struct Jpeg2000Image {
  int width = 0;
  int height = 0;
  std::vector<std::int32_t> samples;  // row-major, sign-correct as the codestream says
  bool isSigned = false;
  int precision = 0;  // bits per sample
};

class Jpeg2000Decoder {
 public:
  // Throws LoadError naming `file`: DecodeFailed for damaged data, SizeMismatch when the
  // codestream's size differs from the DICOM header's, SizeOverBudget before decoding a
  // codestream that declares more than the budget.
  static Jpeg2000Image decode(std::span<const std::uint8_t> data, int expectedWidth,
                              int expectedHeight, const std::string& file);
};

}  // namespace diaphane
