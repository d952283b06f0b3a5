#pragma once
// Reads DICOM image series into a Volume: groups files by study, series and geometry, sorts
// slices along their normal, decodes every supported transfer syntax (JPEG 2000 through
// OpenJPEG, the rest through DCMTK) on several threads, and maps stored values to int16.
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "io/LoadOptions.h"
#include "model/Diagnostics.h"
#include "model/Volume.h"

namespace diaphane {

struct DicomSeriesEntry {  // one geometric series found by a scan
  std::string key;         // unique: SeriesInstanceUID, plus "#2", "#3" for geometry splits
  std::string studyInstanceUid, seriesInstanceUid, seriesDescription, modality;
  int fileCount = 0;
  glm::ivec3 dimensions{0};
};

class DicomSeriesReader {
 public:
  explicit DicomSeriesReader(LoadOptions options = {});
  // path: a folder (scanned recursively), a DICOMDIR (plain folder scan as fallback, with a
  // warning), or one file.
  std::vector<DicomSeriesEntry> scan(const std::string& path, Diagnostics& diagnostics) const;
  // Reads the series with this key (empty: the series with the most slices, warning
  // MultipleSeries when several).
  Volume read(const std::string& path, const std::string& seriesKey,
              Diagnostics& diagnostics) const;
  static bool looksLikeDicom(const std::string& path);  // DICM preamble or a parsable dataset

 private:
  LoadOptions options_;
};

}  // namespace diaphane
