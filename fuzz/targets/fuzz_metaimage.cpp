// MetaImageReader: the .mha header with LOCAL data, raw or zlib-compressed.
#include "FuzzTarget.h"
#include "io/volume/MetaImageReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace diaphane;
  const std::string path = FuzzTarget::writeInput(data, size, ".mha");
  FuzzTarget::acceptLoadError([&] {
    Diagnostics diagnostics;
    (void)MetaImageReader::read(path, diagnostics, FuzzTarget::loadOptions());
  });
  return 0;
}
