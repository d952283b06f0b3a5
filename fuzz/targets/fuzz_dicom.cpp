// The DICOM series reader on one file: header parsing (DCMTK), grouping, slice geometry, pixel
// decoding of every transfer syntax (OpenJPEG for JPEG 2000) and value mapping.
#include "FuzzTarget.h"
#include "io/dicom/DicomSeriesReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace diaphane;
  const std::string path = FuzzTarget::writeInput(data, size, ".dcm");
  FuzzTarget::acceptLoadError([&] {
    Diagnostics diagnostics;
    (void)DicomSeriesReader(FuzzTarget::loadOptions()).read(path, "", diagnostics);
  });
  return 0;
}
