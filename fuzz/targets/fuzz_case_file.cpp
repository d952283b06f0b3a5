// The case JSON: CaseLoader::open classifies the file and reads the manifest (CaseFile), then
// loads the sources it names. A manifest that reads must also survive its own round trip:
// CaseFile::toJson of it must read back (a finding otherwise, reported as an abort). The sources
// the seeds name (FuzzSampleFiles::caseSources) lie beside the input.
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "FuzzSampleFiles.h"
#include "FuzzTarget.h"
#include "io/CaseFile.h"
#include "io/CaseLoader.h"
#include "model/LoadError.h"

namespace {

using namespace diaphane;

// The meshes and volumes the seed manifests name, so that loading the sources runs real readers.
void writeSourcesOnce() {
  static const bool written = [] {
    for (const auto& [name, bytes] : FuzzSampleFiles::caseSources()) {
      std::ofstream(FuzzTarget::siblingPath(name), std::ios::binary | std::ios::trunc) << bytes;
    }
    return true;
  }();
  (void)written;
}

void requireRoundTrip(const std::string& path) {
  Diagnostics diagnostics;
  Case manifest;
  try {
    manifest = CaseFile::readManifest(path, diagnostics);
  } catch (const LoadError&) {
    return;
  }
  const std::string copy = FuzzTarget::siblingPath("roundtrip.diaphane.json");
  std::ofstream(copy, std::ios::trunc) << CaseFile::toJson(manifest, copy);
  try {
    (void)CaseFile::readManifest(copy, diagnostics);
  } catch (const LoadError& error) {
    std::fprintf(stderr, "fuzz_case_file: the written manifest does not read back: %s\n",
                 error.what());
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  writeSourcesOnce();
  const std::string path = FuzzTarget::writeInput(data, size, ".diaphane.json");
  FuzzTarget::acceptLoadError([&] {
    Diagnostics diagnostics;
    (void)CaseLoader::open({path}, diagnostics, FuzzTarget::loadOptions());
  });
  requireRoundTrip(path);
  return 0;
}
