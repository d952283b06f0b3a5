#include "io/mesh/MeshFilePrecheck.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "io/mesh/MeshPrecheckFailure.h"
#include "io/mesh/PlyFilePrecheck.h"
#include "io/mesh/VtkLegacyPrecheck.h"

namespace diaphane {

namespace {

// VTK 9.1's STL reader takes a file as text when its first 256 bytes look like text to
// vtksys::SystemTools::DetectFileType (a few percent of other bytes allowed; form feeds are not
// text to it). Requiring every one of them to be printable, a tab or a line end keeps each file
// on the side VTK reads it as: a "solid" file with binary bytes goes through the binary size
// check (VTK would allocate and fill gigabytes for a huge triangle count read from it).
bool textHead(const char* head, std::size_t size) {
  return std::all_of(head, head + size, [](char c) {
    const auto byte = static_cast<unsigned char>(c);
    return (byte >= 0x20 && byte < 0x7F) || byte == '\n' || byte == '\r' || byte == '\t';
  });
}

// Binary STL: 80-byte header, triangle count, 50 bytes per triangle. ASCII STL starts with
// "solid" and has no fixed size; a binary file may also start with "solid", so the size decides.
void checkStl(const std::string& path) {
  const auto size = std::filesystem::file_size(path);
  std::ifstream stream(path, std::ios::binary);
  char head[256] = {};
  stream.read(head, sizeof head);
  const auto headSize = static_cast<std::size_t>(stream.gcount());
  const bool ascii = std::strncmp(head, "solid", 5) == 0 && textHead(head, headSize);
  if (size < 84) {
    if (!ascii) MeshPrecheckFailure::malformed(path, "shorter than a binary STL header");
    return;
  }
  std::uint32_t count = 0;
  std::memcpy(&count, head + 80, sizeof count);
  const std::uint64_t expected = 84U + 50ULL * count;
  if (size == expected) return;
  if (ascii) return;
  if (size < expected)
    MeshPrecheckFailure::truncated(path, std::to_string(count) + " binary STL triangles", expected,
                                   size);
  MeshPrecheckFailure::malformed(path, "binary STL declares " + std::to_string(count) +
                                           " triangles but has " + std::to_string(size) +
                                           " bytes, expected " + std::to_string(expected));
}

}  // namespace

void MeshFilePrecheck::check(const std::string& path, MeshFormat format) {
  if (format == MeshFormat::Stl) checkStl(path);
  if (format == MeshFormat::Ply) PlyFilePrecheck::check(path);
  if (format == MeshFormat::VtkLegacy) VtkLegacyPrecheck::check(path);
}

}  // namespace diaphane
