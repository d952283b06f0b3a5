#pragma once
// Groups frames into geometric series: by study and series UID, then by orientation, matrix
// and pixel spacing, because one Volume cannot hold frames that disagree on any of them.
#include <string>
#include <vector>

#include "io/dicom/DicomFrameHeader.h"
#include "io/dicom/DicomSeriesReader.h"
#include "model/Diagnostics.h"

namespace diaphane {

struct DicomSeries {
  DicomSeriesEntry entry;
  std::vector<DicomFrameHeader> frames;
};

class DicomSeriesGrouper {
 public:
  static std::vector<DicomSeries> group(std::vector<DicomFrameHeader> frames,
                                        Diagnostics& diagnostics);

 private:
  static bool sameGeometry(const DicomFrameHeader& a, const DicomFrameHeader& b);
  static void describe(DicomSeries& series);
};

}  // namespace diaphane
