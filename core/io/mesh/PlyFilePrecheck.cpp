#include "io/mesh/PlyFilePrecheck.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <vector>

#include "io/mesh/MeshPrecheckFailure.h"
#include "io/mesh/PrecheckValueType.h"

namespace diaphane {
namespace {

// VTK's PLY code reads a line into a 4096-byte buffer and takes the rest as the next line, so a
// longer line would be split differently from what this walk sees.
constexpr std::size_t kVtkLineLimit = 4095;

enum class PlyFormat { Ascii, BinaryLittleEndian, BinaryBigEndian };

using PlyType = PrecheckValueType;

// The type names of the PLY specification and of VTK's reader (int8 ... float64).
bool lookupType(const std::string& name, PlyType& type) {
  static const std::map<std::string, PlyType> types{
      {"char", {1, true, true}},    {"int8", {1, true, true}},     {"uchar", {1, true, false}},
      {"uint8", {1, true, false}},  {"short", {2, true, true}},    {"int16", {2, true, true}},
      {"ushort", {2, true, false}}, {"uint16", {2, true, false}},  {"int", {4, true, true}},
      {"int32", {4, true, true}},   {"uint", {4, true, false}},    {"uint32", {4, true, false}},
      {"float", {4, false, true}},  {"float32", {4, false, true}}, {"double", {8, false, true}},
      {"float64", {8, false, true}}};
  const auto found = types.find(name);
  if (found == types.end()) return false;
  type = found->second;
  return true;
}

struct PlyProperty {
  std::string name;
  bool list = false;
  PlyType countType;
  PlyType itemType;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  PlyFormat format = PlyFormat::Ascii;
  std::vector<PlyElement> elements;
  std::size_t bodyStart = 0;
};

PlyProperty parseProperty(std::istringstream& words, const std::string& path) {
  PlyProperty property;
  std::string type;
  words >> type;
  if (type == "list") {
    property.list = true;
    std::string countType;
    words >> countType >> type;
    if (!lookupType(countType, property.countType) || !property.countType.integer) {
      MeshPrecheckFailure::malformed(path, "PLY list count type '" + countType + "' is not an integer type");
    }
    if (!lookupType(type, property.itemType)) MeshPrecheckFailure::malformed(path, "unknown PLY property type '" + type + "'");
  } else if (!lookupType(type, property.itemType)) {
    MeshPrecheckFailure::malformed(path, "unknown PLY property type '" + type + "'");
  }
  if (!(words >> property.name)) MeshPrecheckFailure::malformed(path, "PLY property without a name");
  return property;
}

PlyHeader parseHeader(const std::string& bytes, const std::string& path) {
  std::istringstream stream(bytes);
  std::string line;
  if (!std::getline(stream, line) || line.rfind("ply", 0) != 0) MeshPrecheckFailure::malformed(path, "no PLY signature");
  PlyHeader header;
  std::string format;
  bool ended = false;
  for (int lines = 0; lines < 10000 && std::getline(stream, line); ++lines) {
    if (line.size() >= kVtkLineLimit) MeshPrecheckFailure::malformed(path, "PLY header line longer than VTK reads");
    // VTK's C strings end at a NUL, which would make it see other names than this walk.
    const bool text = std::all_of(line.begin(), line.end(), [](char c) {
      return static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\r';
    });
    if (!text) MeshPrecheckFailure::malformed(path, "PLY header holds control characters");
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "end_header") {
      ended = !stream.eof();  // the body starts after this line's newline
      break;
    }
    // VTK's header parser gives up, leaking what it built, on any other line (found by
    // fuzz_mesh_ply under LeakSanitizer).
    if (keyword != "format" && keyword != "element" && keyword != "property" && keyword != "comment" &&
        keyword != "obj_info") {
      MeshPrecheckFailure::malformed(path, "unknown PLY header line '" + keyword + "'");
    }
    // VTK leaks what it parsed when a format line has other than three words or comes twice
    // (found by fuzz_mesh_ply under LeakSanitizer).
    if (keyword == "format") {
      std::string version;
      std::string extra;
      if (!format.empty() || !(words >> format >> version) || (words >> extra)) {
        MeshPrecheckFailure::malformed(path, "PLY header needs exactly one 'format TYPE VERSION' line");
      }
    }
    if (keyword == "element") {
      PlyElement element;
      std::string count;
      std::string extra;
      if (!(words >> element.name >> count) || (words >> extra) ||
          count.find_first_not_of("0123456789") != std::string::npos || count.size() > 12) {
        MeshPrecheckFailure::malformed(path, "bad element line");
      }
      element.count = std::stoull(count);
      header.elements.push_back(element);
    }
    if (keyword == "property") {
      if (header.elements.empty()) MeshPrecheckFailure::malformed(path, "property before any element");
      header.elements.back().properties.push_back(parseProperty(words, path));
    }
  }
  if (!ended) MeshPrecheckFailure::malformed(path, "PLY header does not end with an end_header line");
  if (format == "ascii") {
    header.format = PlyFormat::Ascii;
  } else if (format == "binary_little_endian") {
    header.format = PlyFormat::BinaryLittleEndian;
  } else if (format == "binary_big_endian") {
    header.format = PlyFormat::BinaryBigEndian;
  } else {
    MeshPrecheckFailure::malformed(path, "unknown PLY format");
  }
  header.bodyStart = static_cast<std::size_t>(stream.tellg());
  return header;
}

bool isVertexIndexList(const PlyElement& element, const PlyProperty& property) {
  return element.name == "face" && property.list && property.name == "vertex_indices";
}

const PlyElement& vertexElement(const PlyHeader& header, const std::string& path) {
  const auto vertex = std::find_if(header.elements.begin(), header.elements.end(),
                                   [](const PlyElement& e) { return e.name == "vertex"; });
  if (vertex == header.elements.end()) MeshPrecheckFailure::malformed(path, "PLY has no vertex element");
  for (const char* axis : {"x", "y", "z"}) {
    const bool found = std::any_of(vertex->properties.begin(), vertex->properties.end(),
                                   [axis](const PlyProperty& p) { return !p.list && p.name == axis; });
    if (!found) MeshPrecheckFailure::malformed(path, std::string("PLY vertex has no ") + axis);
  }
  return *vertex;
}

// VTK 9.1 reads faces through a "vertex_indices" list and frees memory it never allocated when a
// face element lacks one, when there is no face element, or when an element has no properties
// (double and invalid frees found by fuzz_mesh_ply).
void requireFaceIndexList(const PlyHeader& header, const std::string& path) {
  const bool faces = std::any_of(header.elements.begin(), header.elements.end(),
                                 [](const PlyElement& e) { return e.name == "face"; });
  if (!faces) MeshPrecheckFailure::malformed(path, "PLY has no face element");
  for (const PlyElement& element : header.elements) {
    if (element.properties.empty()) MeshPrecheckFailure::malformed(path, "PLY element " + element.name + " has no properties");
    if (element.name != "face") continue;
    const bool found = std::any_of(element.properties.begin(), element.properties.end(),
                                   [&element](const PlyProperty& p) { return isVertexIndexList(element, p); });
    if (!found) MeshPrecheckFailure::malformed(path, "PLY face element has no vertex_indices list");
  }
}

// Reads the body element by element, checking that it is all there and that faces name vertices.
class PlyBodyWalker {
 public:
  PlyBodyWalker(const std::string& bytes, const PlyHeader& header, std::uint64_t vertexCount,
                const std::string& path)
      : bytes_(bytes), header_(header), vertexCount_(vertexCount), path_(path), position_(header.bodyStart) {}

  void walk() {
    for (const PlyElement& element : header_.elements) {
      // Each instance takes at least one byte: a count beyond the bytes left cannot be there.
      if (element.count > bytes_.size() - std::min(position_, bytes_.size())) {
        MeshPrecheckFailure::truncated(path_, std::to_string(element.count) + " PLY " + element.name + " elements", element.count,
                  bytes_.size() - std::min(position_, bytes_.size()));
      }
      for (std::uint64_t i = 0; i < element.count; ++i) {
        if (header_.format == PlyFormat::Ascii) {
          asciiInstance(element);
        } else {
          binaryInstance(element);
        }
      }
    }
  }

 private:
  void checkIndex(double index) const {
    if (!(index >= 0.0 && index < static_cast<double>(vertexCount_))) {
      MeshPrecheckFailure::malformed(path_, "PLY face names vertex " + std::to_string(static_cast<long long>(index)) + " of " +
                           std::to_string(vertexCount_));
    }
  }

  // VTK's reader takes one line per element and reads as many words as the properties need.
  void asciiInstance(const PlyElement& element) {
    if (position_ >= bytes_.size()) MeshPrecheckFailure::malformed(path_, "PLY body ends before its " + element.name + " elements");
    const std::size_t end = std::min(bytes_.find('\n', position_), bytes_.size());
    if (end - position_ >= kVtkLineLimit) MeshPrecheckFailure::malformed(path_, "PLY line longer than VTK reads");
    // VTK splits the line as a C string: a NUL would end it early (strtod on a missing word;
    // found by fuzz_mesh_ply).
    if (bytes_.find('\0', position_) < end) MeshPrecheckFailure::malformed(path_, "PLY ASCII line holds a NUL byte");
    std::istringstream words(bytes_.substr(position_, end - position_));
    position_ = end + 1;
    for (const PlyProperty& property : element.properties) {
      std::uint64_t items = 1;
      if (property.list) {
        double count = -1.0;
        if (!(words >> count) || !(count >= 0.0 && count <= 1e9)) MeshPrecheckFailure::malformed(path_, "bad PLY list count");
        items = static_cast<std::uint64_t>(count);
      }
      for (std::uint64_t k = 0; k < items; ++k) {
        std::string word;
        if (!(words >> word)) MeshPrecheckFailure::malformed(path_, "PLY " + element.name + " line has too few values");
        if (isVertexIndexList(element, property)) {
          char* parsedEnd = nullptr;
          const double index = std::strtod(word.c_str(), &parsedEnd);
          if (parsedEnd == word.c_str()) MeshPrecheckFailure::malformed(path_, "PLY face index '" + word + "' is not a number");
          checkIndex(index);
        }
      }
    }
  }

  double binaryValue(const PlyType& type) {
    if (bytes_.size() - position_ < type.bytes) MeshPrecheckFailure::malformed(path_, "PLY body is truncated");
    unsigned char raw[8] = {};
    std::memcpy(raw, bytes_.data() + position_, type.bytes);
    position_ += type.bytes;
    if (header_.format == PlyFormat::BinaryBigEndian) std::reverse(raw, raw + type.bytes);
    if (!type.integer) {
      if (type.bytes == 4) {
        float value = 0.0F;
        std::memcpy(&value, raw, sizeof value);
        return static_cast<double>(value);
      }
      double value = 0.0;
      std::memcpy(&value, raw, sizeof value);
      return value;
    }
    std::uint64_t bits = 0;
    for (std::size_t b = type.bytes; b-- > 0;) bits = (bits << 8U) | raw[b];
    if (type.isSigned && type.bytes < 8 && (bits >> (8U * type.bytes - 1U)) != 0) {
      return static_cast<double>(static_cast<std::int64_t>(bits) - (std::int64_t{1} << (8U * type.bytes)));
    }
    return static_cast<double>(bits);
  }

  void binaryInstance(const PlyElement& element) {
    for (const PlyProperty& property : element.properties) {
      std::uint64_t items = 1;
      if (property.list) {
        const double count = binaryValue(property.countType);
        if (!(count >= 0.0)) MeshPrecheckFailure::malformed(path_, "negative PLY list count");
        items = static_cast<std::uint64_t>(count);
        if (items > (bytes_.size() - position_) / property.itemType.bytes) MeshPrecheckFailure::malformed(path_, "PLY body is truncated");
      }
      for (std::uint64_t k = 0; k < items; ++k) {
        const double value = binaryValue(property.itemType);
        if (isVertexIndexList(element, property)) checkIndex(value);
      }
    }
  }

  const std::string& bytes_;
  const PlyHeader& header_;
  std::uint64_t vertexCount_;
  const std::string& path_;
  std::size_t position_;
};

}  // namespace

void PlyFilePrecheck::check(const std::string& path) {
  std::ifstream stream(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
  const PlyHeader header = parseHeader(bytes, path);
  const PlyElement& vertex = vertexElement(header, path);
  requireFaceIndexList(header, path);
  PlyBodyWalker(bytes, header, vertex.count, path).walk();
}

}  // namespace diaphane
