#pragma once
// Finds the DICOM files under a path and reads their headers. Files that cannot be used are
// skipped with a FileSkipped warning, so one bad file does not cost the whole folder.
#include <optional>
#include <string>
#include <vector>

#include "io/LoadOptions.h"
#include "io/dicom/DicomFrameHeader.h"
#include "model/Diagnostics.h"
#include "model/LoadError.h"

namespace diaphane {

struct DicomScanResult {
  std::vector<DicomFrameHeader> frames;      // by file path, then frame
  std::optional<LoadError> singleFileError;  // when the path is one unusable file
  std::size_t skipped = 0;
};

class DicomFileScanner {
 public:
  explicit DicomFileScanner(const LoadOptions& options) : options_(options) {}
  DicomScanResult scan(const std::string& path, Diagnostics& diagnostics) const;

 private:
  static std::vector<std::string> filesUnder(const std::string& folder);
  const LoadOptions& options_;
};

}  // namespace diaphane
