// NiftiReader: NIfTI-1 and NIfTI-2 headers in both byte orders, plain or gzip (by content).
#include "FuzzTarget.h"
#include "io/volume/NiftiReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace diaphane;
  const std::string path = FuzzTarget::writeInput(data, size, ".nii");
  FuzzTarget::acceptLoadError([&] {
    Diagnostics diagnostics;
    (void)NiftiReader::read(path, diagnostics, FuzzTarget::loadOptions());
  });
  return 0;
}
