#pragma once
// What the header scan learns about one file and each of its frames, enough to group, sort and
// later decode without parsing the header semantics again.
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "model/VolumeInfo.h"

namespace diaphane {

struct DicomModalityLut {
  std::int32_t firstStoredValue = 0;
  std::vector<std::int32_t> values;  // empty: no LUT
};

struct DicomFileHeader {
  std::string path;
  std::string transferSyntaxUid;
  std::string sopClassUid;
  VolumeInfo info;  // UTF-8 metadata of this file (study, series, patient...)
  int rows = 0;
  int columns = 0;
  int numberOfFrames = 1;
  int bitsAllocated = 16;
  int bitsStored = 16;
  int highBit = 15;
  int pixelRepresentation = 0;  // 1: two's complement
  DicomModalityLut modalityLut;
  std::string seriesNumber;

  [[nodiscard]] std::uint64_t frameBytes() const;
};

struct DicomFrameHeader {
  std::shared_ptr<const DicomFileHeader> file;
  int frame = 0;                           // index inside the file
  glm::dvec3 rowCosine{1.0, 0.0, 0.0};     // ImageOrientationPatient[0..2]: along a row (i)
  glm::dvec3 columnCosine{0.0, 1.0, 0.0};  // ImageOrientationPatient[3..5]: down a column (j)
  glm::dvec3 position{0.0};                // ImagePositionPatient, LPS mm
  glm::dvec2 pixelSpacing{1.0, 1.0};       // [0] between rows, [1] between columns
  double sliceSpacingHint = 0.0;           // SpacingBetweenSlices or SliceThickness
  double rescaleSlope = 1.0;
  double rescaleIntercept = 0.0;
  bool hasRescale = false;

  [[nodiscard]] glm::dvec3 normal() const { return glm::cross(rowCosine, columnCosine); }
};

}  // namespace diaphane
