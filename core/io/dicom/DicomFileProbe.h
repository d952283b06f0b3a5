#pragma once
// Cheap tests on a file's first bytes, so that folder scans do not hand every README or binary
// blob to the DICOM parser.
#include <string>

namespace diaphane {

class DicomFileProbe {
 public:
  // "DICM" at offset 128 (Part 10 file).
  static bool hasPreamble(const std::string& path);
  // Part 10 file, or a bare dataset starting with a group 0002 or 0008 tag in either byte order.
  static bool mayBeDicom(const std::string& path);
  static bool isDicomdirName(const std::string& path);
};

}  // namespace diaphane
