#pragma once
// Decodes the frames of one file into int16 slices. Uncompressed data is read straight from the
// element, JPEG/JPEG-LS/RLE through DCMTK's codecs, JPEG 2000 fragment by fragment through
// OpenJPEG.
#include <cstdint>
#include <vector>

#include "io/dicom/DicomFrameHeader.h"

class DcmDataset;

namespace diaphane {

struct DicomFrameTarget {
  const DicomFrameHeader* frame = nullptr;
  std::int16_t* destination = nullptr;  // rows * columns values
};

class DicomPixelDecoder {
 public:
  // Throws LoadError naming the file. Returns the number of values clamped to int16.
  static std::uint64_t decode(const DicomFileHeader& file,
                              const std::vector<DicomFrameTarget>& targets);

 private:
  static std::uint64_t decodeUncompressed(DcmDataset& dataset, const DicomFileHeader& file,
                                          const std::vector<DicomFrameTarget>& targets);
  static std::uint64_t decodeJpeg2000(DcmDataset& dataset, const DicomFileHeader& file,
                                      const std::vector<DicomFrameTarget>& targets);
};

}  // namespace diaphane
