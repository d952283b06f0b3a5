#include "io/dicom/DicomFileProbe.h"

#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace diaphane {
namespace {

constexpr std::size_t kProbeBytes = 132;

std::size_t readStart(const std::string& path, std::array<char, kProbeBytes>& bytes) {
  std::ifstream stream(path, std::ios::binary);
  if (!stream) return 0;
  stream.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return static_cast<std::size_t>(stream.gcount());
}

}  // namespace

bool DicomFileProbe::hasPreamble(const std::string& path) {
  std::array<char, kProbeBytes> bytes{};
  return readStart(path, bytes) == kProbeBytes && std::memcmp(bytes.data() + 128, "DICM", 4) == 0;
}

bool DicomFileProbe::mayBeDicom(const std::string& path) {
  std::array<char, kProbeBytes> bytes{};
  const std::size_t count = readStart(path, bytes);
  if (count == kProbeBytes && std::memcmp(bytes.data() + 128, "DICM", 4) == 0) return true;
  if (count < 8) return false;
  const auto b0 = static_cast<unsigned char>(bytes[0]);
  const auto b1 = static_cast<unsigned char>(bytes[1]);
  const bool littleGroup = b1 == 0 && (b0 == 0x02 || b0 == 0x08);
  const bool bigGroup = b0 == 0 && (b1 == 0x02 || b1 == 0x08);
  return littleGroup || bigGroup;
}

bool DicomFileProbe::isDicomdirName(const std::string& path) {
  return std::filesystem::path(path).filename() == "DICOMDIR";
}

}  // namespace diaphane
