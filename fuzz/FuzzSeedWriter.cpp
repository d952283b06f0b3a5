// diaphane-fuzz-seeds OUT: writes the generated seeds of every target to OUT/<target>/<file>
// (FuzzSampleFiles). scripts/run-fuzz.sh adds the real DICOM files beside them.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "FuzzSampleFiles.h"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (argc != 2) {
    std::cerr << "usage: diaphane-fuzz-seeds OUT_FOLDER\n";
    return 2;
  }
  std::size_t written = 0;
  for (const auto& [target, files] : diaphane::FuzzSampleFiles::seedsByTarget()) {
    const fs::path folder = fs::path(argv[1]) / target;
    fs::create_directories(folder);
    for (const auto& [name, bytes] : files) {
      std::ofstream out(folder / name, std::ios::binary | std::ios::trunc);
      out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
      if (!out) {
        std::cerr << "diaphane-fuzz-seeds: cannot write " << (folder / name).string() << "\n";
        return 1;
      }
      ++written;
    }
  }
  std::cout << "diaphane-fuzz-seeds: " << written << " files\n";
  return 0;
}
