#pragma once
// Descriptive metadata of an image series, for the case panel. Strings are UTF-8.
// Patient fields are shown in the UI only; they never go into logs (see privacy in README).
#include <string>

namespace diaphane {

struct VolumeInfo {
  std::string patientName;
  std::string patientId;
  std::string patientBirthDate;
  std::string patientSex;
  std::string studyDescription;
  std::string studyDate;
  std::string studyInstanceUid;
  std::string seriesDescription;
  std::string seriesNumber;
  std::string seriesInstanceUid;
  std::string modality;
  std::string manufacturer;
  std::string transferSyntax;  // UID of the first file, for DICOM
  std::string sourceFormat;    // "DICOM", "NIfTI", "NRRD", "MetaImage", "VTI"
  std::string valueUnit;       // "HU" for CT with a rescale, otherwise "" (raw stored values)
  int fileCount = 0;

  bool operator==(const VolumeInfo&) const = default;
};

}  // namespace diaphane
