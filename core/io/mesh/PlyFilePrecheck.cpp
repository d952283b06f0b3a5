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

// The words VTK's get_words makes of a line: everything from "vertex_index" on becomes
// "vertex_indices" (the reader's one accepted spelling), and only spaces, tabs and carriage
// returns separate words. Any other split would let this walk count other words than VTK reads
// (a word like "3+0" is one word to VTK and two numbers to a stream).
std::vector<std::string> vtkWords(std::string line) {
  const std::size_t renamed = line.find("vertex_index");
  if (renamed != std::string::npos) line = line.substr(0, renamed) + "vertex_indices";
  std::vector<std::string> words;
  std::string word;
  for (const char c : line) {
    if (c == ' ' || c == '\t' || c == '\r') {
      if (!word.empty()) words.push_back(std::move(word));
      word.clear();
    } else {
      word += c;
    }
  }
  if (!word.empty()) words.push_back(std::move(word));
  return words;
}

PlyType propertyType(const std::string& name, const std::string& path) {
  PlyType type;
  if (!lookupType(name, type))
    MeshPrecheckFailure::malformed(path, "unknown PLY property type '" + name + "'");
  return type;
}

// "property TYPE NAME" or "property list COUNTTYPE TYPE NAME"; words past the name are ignored,
// as VTK does.
PlyProperty parseProperty(const std::vector<std::string>& words, const std::string& path) {
  PlyProperty property;
  property.list = words.size() > 1 && words[1] == "list";
  const std::size_t nameAt = property.list ? 4 : 2;
  if (words.size() <= nameAt)
    MeshPrecheckFailure::malformed(path, "PLY property line has too few words");
  if (property.list) {
    if (!lookupType(words[2], property.countType) || !property.countType.integer) {
      MeshPrecheckFailure::malformed(
          path, "PLY list count type '" + words[2] + "' is not an integer type");
    }
  }
  property.itemType = propertyType(words[nameAt - 1], path);
  property.name = words[nameAt];
  return property;
}

PlyHeader parseHeader(const std::string& bytes, const std::string& path) {
  std::istringstream stream(bytes);
  std::string line;
  if (!std::getline(stream, line) || line.rfind("ply", 0) != 0)
    MeshPrecheckFailure::malformed(path, "no PLY signature");
  PlyHeader header;
  std::string format;
  bool ended = false;
  for (int lines = 0; lines < 10000 && std::getline(stream, line); ++lines) {
    if (line.size() >= kVtkLineLimit)
      MeshPrecheckFailure::malformed(path, "PLY header line longer than VTK reads");
    // VTK's C strings end at a NUL, which would make it see other names than this walk.
    const bool text = std::all_of(line.begin(), line.end(), [](char c) {
      return static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\r';
    });
    if (!text) MeshPrecheckFailure::malformed(path, "PLY header holds control characters");
    const std::vector<std::string> words = vtkWords(line);
    const std::string keyword = words.empty() ? std::string() : words[0];
    if (keyword == "end_header") {
      ended = !stream.eof();  // the body starts after this line's newline
      break;
    }
    // VTK's header parser gives up, leaking what it built, on any other line.
    if (keyword != "format" && keyword != "element" && keyword != "property" &&
        keyword != "comment" && keyword != "obj_info") {
      MeshPrecheckFailure::malformed(path, "unknown PLY header line '" + keyword + "'");
    }
    // VTK leaks what it parsed when a format line has other than three words or comes twice.
    if (keyword == "format") {
      if (!format.empty() || words.size() != 3) {
        MeshPrecheckFailure::malformed(path,
                                       "PLY header needs exactly one 'format TYPE VERSION' line");
      }
      format = words[1];
    }
    if (keyword == "element") {
      if (words.size() != 3 || words[2].find_first_not_of("0123456789") != std::string::npos ||
          words[2].size() > 12) {
        MeshPrecheckFailure::malformed(path, "bad element line");
      }
      PlyElement element;
      element.name = words[1];
      element.count = std::stoull(words[2]);
      header.elements.push_back(element);
    }
    if (keyword == "property") {
      if (header.elements.empty())
        MeshPrecheckFailure::malformed(path, "property before any element");
      header.elements.back().properties.push_back(parseProperty(words, path));
    }
  }
  if (!ended)
    MeshPrecheckFailure::malformed(path, "PLY header does not end with an end_header line");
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
  if (vertex == header.elements.end())
    MeshPrecheckFailure::malformed(path, "PLY has no vertex element");
  for (const char* axis : {"x", "y", "z"}) {
    const bool found =
        std::any_of(vertex->properties.begin(), vertex->properties.end(),
                    [axis](const PlyProperty& p) { return !p.list && p.name == axis; });
    if (!found) MeshPrecheckFailure::malformed(path, std::string("PLY vertex has no ") + axis);
  }
  // VTK 9.1 writes through a pointer it never set for a list property of the vertex element
  // (a crash in ascii_get_element).
  const bool list = std::any_of(vertex->properties.begin(), vertex->properties.end(),
                                [](const PlyProperty& p) { return p.list; });
  if (list) MeshPrecheckFailure::malformed(path, "PLY vertex element has a list property");
  return *vertex;
}

// VTK 9.1 reads faces through a "vertex_indices" list and frees memory it never allocated when a
// face element lacks one, when there is no face element, or when an element has no properties.
void requireFaceIndexList(const PlyHeader& header, const std::string& path) {
  const bool faces = std::any_of(header.elements.begin(), header.elements.end(),
                                 [](const PlyElement& e) { return e.name == "face"; });
  if (!faces) MeshPrecheckFailure::malformed(path, "PLY has no face element");
  for (const PlyElement& element : header.elements) {
    if (element.properties.empty())
      MeshPrecheckFailure::malformed(path, "PLY element " + element.name + " has no properties");
    if (element.name != "face") continue;
    const bool found =
        std::any_of(element.properties.begin(), element.properties.end(),
                    [&element](const PlyProperty& p) { return isVertexIndexList(element, p); });
    if (!found) MeshPrecheckFailure::malformed(path, "PLY face element has no vertex_indices list");
  }
}

// VTK 9.1 reads the vertex and face elements only, each from wherever the file is when it gets
// to it: another element before them would be read as their data (a face naming vertex
// 50331648 of 1), and a second vertex or face element would replace
// the first. So: one of each, and any other element after both.
void requireVtkElementLayout(const PlyHeader& header, const std::string& path) {
  int vertices = 0;
  int faces = 0;
  for (const PlyElement& element : header.elements) {
    if (element.name == "vertex") {
      ++vertices;
    } else if (element.name == "face") {
      ++faces;
    } else if (vertices == 0 || faces == 0) {
      MeshPrecheckFailure::malformed(
          path, "PLY element " + element.name + " comes before the vertex and face elements");
    }
  }
  if (vertices != 1 || faces != 1)
    MeshPrecheckFailure::malformed(path, "PLY needs exactly one vertex and one face element");
}

// Reads the body element by element, checking that it is all there and that faces name vertices.
class PlyBodyWalker {
 public:
  PlyBodyWalker(const std::string& bytes, const PlyHeader& header, std::uint64_t vertexCount,
                const std::string& path)
      : bytes_(bytes),
        header_(header),
        vertexCount_(vertexCount),
        path_(path),
        position_(header.bodyStart) {}

  void walk() {
    for (const PlyElement& element : header_.elements) {
      // Each instance takes at least one byte: a count beyond the bytes left cannot be there.
      if (element.count > bytes_.size() - std::min(position_, bytes_.size())) {
        MeshPrecheckFailure::truncated(
            path_, std::to_string(element.count) + " PLY " + element.name + " elements",
            element.count, bytes_.size() - std::min(position_, bytes_.size()));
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
      MeshPrecheckFailure::malformed(path_, "PLY face names vertex " +
                                                std::to_string(static_cast<long long>(index)) +
                                                " of " + std::to_string(vertexCount_));
    }
  }

  // VTK's reader takes one line per element and reads as many words as the properties need,
  // without looking at how many the line has.
  void asciiInstance(const PlyElement& element) {
    if (position_ >= bytes_.size())
      MeshPrecheckFailure::malformed(path_,
                                     "PLY body ends before its " + element.name + " elements");
    const std::size_t end = bytes_.find('\n', position_);
    // VTK ends its scan of a word only at a space, which the newline becomes: in a last line
    // without one it reads on past the string into an earlier line's bytes (a double free).
    if (end == std::string::npos)
      MeshPrecheckFailure::malformed(path_, "PLY ASCII line does not end with a newline");
    if (end - position_ >= kVtkLineLimit)
      MeshPrecheckFailure::malformed(path_, "PLY line longer than VTK reads");
    // VTK splits the line as a C string: a NUL would end it early (strtod on a missing word).
    if (bytes_.find('\0', position_) < end)
      MeshPrecheckFailure::malformed(path_, "PLY ASCII line holds a NUL byte");
    const std::vector<std::string> words = vtkWords(bytes_.substr(position_, end - position_));
    position_ = end + 1;
    std::size_t next = 0;
    const auto word = [&]() -> const std::string& {
      if (next >= words.size())
        MeshPrecheckFailure::malformed(path_, "PLY " + element.name + " line has too few values");
      return words[next++];
    };
    for (const PlyProperty& property : element.properties) {
      std::uint64_t items = 1;
      if (property.list) {
        const long long count = vtkAsciiInteger(word(), property.countType);
        if (count < 0 || count > 1000000000)
          MeshPrecheckFailure::malformed(path_, "bad PLY list count");
        items = static_cast<std::uint64_t>(count);
      }
      for (std::uint64_t k = 0; k < items; ++k) {
        const std::string& value = word();
        if (isVertexIndexList(element, property))
          checkIndex(static_cast<double>(vtkAsciiInteger(value, property.itemType)));
      }
    }
  }

  // The int VTK's get_ascii_item makes of a word: atoi for the signed and small types, strtoul
  // truncated to unsigned int for uint, and a float converted to int (undefined out of range,
  // so refused here).
  long long vtkAsciiInteger(const std::string& word, const PlyType& type) const {
    if (!type.integer) {
      const double value = std::atof(word.c_str());
      if (!(value > -2147483649.0 && value < 2147483648.0))
        MeshPrecheckFailure::malformed(path_, "PLY value '" + word + "' is out of range");
      return static_cast<int>(value);
    }
    if (type.bytes == 4 && !type.isSigned) {
      return static_cast<int>(static_cast<unsigned int>(std::strtoul(word.c_str(), nullptr, 10)));
    }
    const long long value = std::strtoll(word.c_str(), nullptr, 10);
    if (value < INT32_MIN || value > INT32_MAX)
      MeshPrecheckFailure::malformed(path_, "PLY value '" + word + "' is out of range");
    return value;
  }

  double binaryValue(const PlyType& type) {
    if (bytes_.size() - position_ < type.bytes)
      MeshPrecheckFailure::malformed(path_, "PLY body is truncated");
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
      return static_cast<double>(static_cast<std::int64_t>(bits) -
                                 (std::int64_t{1} << (8U * type.bytes)));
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
        if (items > (bytes_.size() - position_) / property.itemType.bytes)
          MeshPrecheckFailure::malformed(path_, "PLY body is truncated");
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
  const std::string bytes((std::istreambuf_iterator<char>(stream)),
                          std::istreambuf_iterator<char>());
  const PlyHeader header = parseHeader(bytes, path);
  const PlyElement& vertex = vertexElement(header, path);
  requireFaceIndexList(header, path);
  requireVtkElementLayout(header, path);
  PlyBodyWalker(bytes, header, vertex.count, path).walk();
}

}  // namespace diaphane
