// MeshFileReader on STL: MeshFilePrecheck's binary size check, then VTK's STL reader.
#include "FuzzTarget.h"
#include "io/mesh/MeshFileReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace diaphane;
  const std::string path = FuzzTarget::writeInput(data, size, ".stl");
  FuzzTarget::acceptLoadError([&] {
    Diagnostics diagnostics;
    (void)MeshFileReader::read(path, diagnostics);
  });
  return 0;
}
