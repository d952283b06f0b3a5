// NrrdReader: the header, raw/gzip/ascii data, and the Segment<N>_* fields of a .seg.nrrd.
#include "FuzzTarget.h"
#include "io/volume/NrrdReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace diaphane;
  const std::string path = FuzzTarget::writeInput(data, size, ".seg.nrrd");
  FuzzTarget::acceptLoadError([&] {
    Diagnostics diagnostics;
    (void)NrrdReader::read(path, diagnostics, FuzzTarget::loadOptions());
  });
  FuzzTarget::acceptLoadError([&] {
    Diagnostics diagnostics;
    (void)NrrdReader::readLabelDescriptions(path, diagnostics);
  });
  return 0;
}
