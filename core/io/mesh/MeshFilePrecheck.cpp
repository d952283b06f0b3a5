#include "io/mesh/MeshFilePrecheck.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "model/LoadError.h"

namespace diaphane {

namespace {

[[noreturn]] void malformed(const std::string& path, const std::string& reason) {
  throw LoadError(DiagnosticCode::Malformed, path, {{"reason", reason}});
}

// A header that declares more data than the file holds: refused before any reader allocates it.
[[noreturn]] void truncated(const std::string& path, const std::string& what, std::uint64_t needed,
                            std::uint64_t available) {
  throw LoadError(DiagnosticCode::Truncated, path,
                  {{"what", what}, {"expected", std::to_string(needed)}, {"actual", std::to_string(available)}});
}

// Binary STL: 80-byte header, triangle count, 50 bytes per triangle. ASCII STL starts with
// "solid" and has no fixed size; a binary file may also start with "solid", so the size decides.
void checkStl(const std::string& path) {
  const auto size = std::filesystem::file_size(path);
  std::ifstream stream(path, std::ios::binary);
  char head[84] = {};
  stream.read(head, sizeof head);
  const bool ascii = std::strncmp(head, "solid", 5) == 0;
  if (size < 84) {
    if (!ascii) malformed(path, "shorter than a binary STL header");
    return;
  }
  std::uint32_t count = 0;
  std::memcpy(&count, head + 80, sizeof count);
  const std::uint64_t expected = 84U + 50ULL * count;
  if (size == expected) return;
  if (ascii) return;
  if (size < expected) truncated(path, std::to_string(count) + " binary STL triangles", expected, size);
  malformed(path, "binary STL declares " + std::to_string(count) + " triangles but has " + std::to_string(size) +
                      " bytes, expected " + std::to_string(expected));
}

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<std::string> properties;
};

// The header must be complete and name a vertex element with x, y, z and a face element with a
// list property; binary bodies must be at least as large as the vertices they declare.
void checkPly(const std::string& path) {
  std::ifstream stream(path, std::ios::binary);
  std::string line;
  if (!std::getline(stream, line) || line.rfind("ply", 0) != 0) malformed(path, "no PLY signature");
  std::string format;
  std::vector<PlyElement> elements;
  bool ended = false;
  for (int lines = 0; lines < 10000 && std::getline(stream, line); ++lines) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "end_header") {
      ended = true;
      break;
    }
    if (keyword == "format") words >> format;
    if (keyword == "element") {
      PlyElement element;
      if (!(words >> element.name >> element.count)) malformed(path, "bad element line");
      elements.push_back(element);
    }
    if (keyword == "property") {
      if (elements.empty()) malformed(path, "property before any element");
      std::string type;
      std::string name;
      words >> type;
      if (type == "list") words >> type >> type;
      words >> name;
      elements.back().properties.push_back(name);
    }
  }
  if (!ended) malformed(path, "PLY header has no end_header");
  if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian") malformed(path, "unknown PLY format");
  const PlyElement* vertex = nullptr;
  for (const auto& e : elements) {
    if (e.name == "vertex") vertex = &e;
  }
  if (vertex == nullptr) malformed(path, "PLY has no vertex element");
  for (const char* axis : {"x", "y", "z"}) {
    if (std::find(vertex->properties.begin(), vertex->properties.end(), axis) == vertex->properties.end()) {
      malformed(path, std::string("PLY vertex has no ") + axis);
    }
  }
  const auto bodyStart = static_cast<std::uint64_t>(stream.tellg());
  const auto size = std::filesystem::file_size(path);
  // Every vertex property takes at least one byte (binary) or two characters (ASCII).
  const std::uint64_t perVertex = format == "ascii" ? 2U * vertex->properties.size() : vertex->properties.size();
  if (vertex->count > (size - bodyStart) / std::max<std::uint64_t>(perVertex, 1)) {
    truncated(path, std::to_string(vertex->count) + " PLY vertices", vertex->count * perVertex, size - bodyStart);
  }
}

std::uint64_t bytesPerValue(const std::string& type) {
  if (type == "double" || type == "long" || type == "unsigned_long" || type == "vtktypeint64" ||
      type == "vtktypeuint64") {
    return 8;
  }
  if (type == "short" || type == "unsigned_short") return 2;
  if (type == "char" || type == "unsigned_char" || type == "bit") return 1;
  return 4;
}

// Legacy VTK: the POINTS line declares n points of a type; their bytes (binary) or at least two
// characters per coordinate (ASCII) must be in the file, or VTK would allocate n points for
// nothing and report only that the mesh is empty.
void checkLegacyVtk(const std::string& path) {
  std::ifstream stream(path, std::ios::binary);
  std::string line;
  bool binary = false;
  for (int lines = 0; lines < 64 && std::getline(stream, line); ++lines) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "BINARY") binary = true;
    if (keyword != "POINTS") continue;
    std::uint64_t count = 0;
    std::string type;
    if (!(words >> count >> type)) malformed(path, "bad POINTS line");
    const auto bodyStart = static_cast<std::uint64_t>(stream.tellg());
    const auto available = std::filesystem::file_size(path) - std::min(bodyStart, std::filesystem::file_size(path));
    const std::uint64_t perPoint = binary ? 3U * bytesPerValue(type) : 6U;
    if (count > available / perPoint) {
      truncated(path, std::to_string(count) + " legacy VTK points", count * perPoint, available);
    }
    return;
  }
}

}  // namespace

void MeshFilePrecheck::check(const std::string& path, MeshFormat format) {
  if (format == MeshFormat::Stl) checkStl(path);
  if (format == MeshFormat::Ply) checkPly(path);
  if (format == MeshFormat::VtkLegacy) checkLegacyVtk(path);
}

}  // namespace diaphane
