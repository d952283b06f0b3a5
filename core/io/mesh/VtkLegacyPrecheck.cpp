#include "io/mesh/VtkLegacyPrecheck.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <vector>

#include "io/mesh/MeshPrecheckFailure.h"
#include "io/mesh/PrecheckValueType.h"

namespace diaphane {
namespace {

// VTK compares keywords by prefix, lower-cased (strncmp(line, "polygons", 8)).
bool startsWith(const std::string& word, const char* keyword) {
  return word.rfind(keyword, 0) == 0;
}

// Section keywords: a METADATA block holding one would be read differently by VTK and by us.
bool sectionKeyword(const std::string& word) {
  for (const char* keyword : {"field", "points", "vertices", "lines", "polygons", "triangle_strips",
                              "point_data", "cell_data"}) {
    if (startsWith(word, keyword)) return true;
  }
  return false;
}

// What `stream >> value` reads whole: [+-]digits for integers; [+-]digits[.digits][e[+-]digits]
// (or .digits) for floating point, no nan or inf. VTK 9.1's legacy reader dereferences a null
// array after a failed POINTS read, so every ASCII value must read.
bool plainNumber(const std::string& word, bool integer) {
  std::size_t i = 0;
  const auto digits = [&word, &i] {
    const std::size_t start = i;
    while (i < word.size() && std::isdigit(static_cast<unsigned char>(word[i])) != 0) ++i;
    return i - start;
  };
  if (i < word.size() && (word[i] == '+' || word[i] == '-')) ++i;
  std::size_t mantissa = digits();
  if (integer) return mantissa > 0 && i == word.size();
  if (i < word.size() && word[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return false;
  if (i < word.size() && (word[i] == 'e' || word[i] == 'E')) {
    ++i;
    if (i < word.size() && (word[i] == '+' || word[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  return i == word.size();
}

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

using ValueType = PrecheckValueType;

// Fixed-size numeric types of the legacy format; false for bit, string, variant and the like.
bool lookupType(const std::string& name, ValueType& type) {
  static const std::map<std::string, ValueType> types{
      {"char", {1, true, true}},
      {"signed_char", {1, true, true}},
      {"unsigned_char", {1, true, false}},
      {"short", {2, true, true}},
      {"unsigned_short", {2, true, false}},
      {"int", {4, true, true}},
      {"unsigned_int", {4, true, false}},
      {"long", {8, true, true}},
      {"unsigned_long", {8, true, false}},
      {"vtktypeint8", {1, true, true}},
      {"vtktypeuint8", {1, true, false}},
      {"vtktypeint16", {2, true, true}},
      {"vtktypeuint16", {2, true, false}},
      {"vtktypeint32", {4, true, true}},
      {"vtktypeuint32", {4, true, false}},
      {"vtktypeint64", {8, true, true}},
      {"vtktypeuint64", {8, true, false}},
      {"float", {4, false, true}},
      {"double", {8, false, true}},
      {"vtkidtype", {4, true, true}}};  // VTK writes and reads vtkIdType as int32
  const auto found = types.find(lower(name));
  if (found == types.end()) return false;
  type = found->second;
  return true;
}

constexpr std::size_t kVtkWordLimit = 256;  // VTK's line and word buffers

class Walker {
 public:
  Walker(std::string bytes, std::string path) : bytes_(std::move(bytes)), path_(std::move(path)) {}

  void walk() {
    const std::string version = line();
    if (version.rfind("# vtk DataFile Version", 0) != 0) return;  // VTK refuses it
    // As vtkDataReader: "%d.%d" right after the 22-character prefix, else version 0.0.
    int major = 0;
    int minor = 0;
    majorVersion_ = std::sscanf(version.c_str() + 22, "%d.%d", &major, &minor) == 2 ? major : 0;
    (void)line();  // the free-text title
    const std::string mode = lower(token());
    if (!startsWith(mode, "ascii") && !startsWith(mode, "binary")) return;
    binary_ = startsWith(mode, "binary");
    if (!startsWith(lower(token()), "dataset") || !startsWith(lower(token()), "polydata")) return;
    while (true) {
      const std::string keyword = lower(token());
      if (startsWith(keyword, "field")) {
        if (!field()) return;
      } else if (startsWith(keyword, "points")) {
        points();
      } else if (startsWith(keyword, "vertices") || startsWith(keyword, "lines") ||
                 startsWith(keyword, "polygons") || startsWith(keyword, "triangle_strips")) {
        cells(keyword);
      } else {
        return;  // POINT_DATA, CELL_DATA, the end, or a word VTK refuses
      }
    }
  }

 private:
  void skipSpace() {
    while (position_ < bytes_.size() &&
           std::isspace(static_cast<unsigned char>(bytes_[position_])) != 0)
      ++position_;
  }

  // VTK reads words and lines into 256-byte buffers: a longer one would be split where this walk
  // is not, or fail the read.
  std::string token() {
    skipSpace();
    const std::size_t start = position_;
    while (position_ < bytes_.size() &&
           std::isspace(static_cast<unsigned char>(bytes_[position_])) == 0)
      ++position_;
    if (position_ - start >= kVtkWordLimit)
      MeshPrecheckFailure::malformed(path_, "a word longer than VTK reads");
    return bytes_.substr(start, position_ - start);
  }

  std::string line() {
    const std::size_t end = std::min(bytes_.find('\n', position_), bytes_.size());
    if (end - position_ >= kVtkWordLimit)
      MeshPrecheckFailure::malformed(path_, "a line longer than VTK reads");
    std::string text = bytes_.substr(position_, end - position_);
    position_ = std::min(end + 1, bytes_.size());
    return text;
  }

  // Counts are read into an int; when that read fails VTK goes on with a null array.
  std::uint64_t count(const std::string& what) {
    const std::string word = token();
    const long long value =
        plainNumber(word, true) && word.size() < 12 ? std::strtoll(word.c_str(), nullptr, 10) : -1;
    if (value < 0 || value > std::numeric_limits<int>::max())
      MeshPrecheckFailure::malformed(path_, "bad " + what + " count");
    return static_cast<std::uint64_t>(value);
  }

  ValueType type(const std::string& what) {
    const std::string name = token();
    ValueType result;
    if (!lookupType(name, result))
      MeshPrecheckFailure::malformed(path_, what + " has unsupported type '" + name + "'");
    return result;
  }

  // Binary data starts after the rest of the keyword's line, big-endian.
  void startData() {
    if (binary_) (void)line();
  }

  void requireBytes(std::uint64_t values, const ValueType& valueType,
                    const std::string& what) const {
    const std::uint64_t left = bytes_.size() - position_;
    if (values > left / valueType.bytes)
      MeshPrecheckFailure::truncated(path_, what, values * valueType.bytes, left);
  }

  // The next value of `valueType` (integers exactly; floating point only to be skipped).
  long long value(const ValueType& valueType, const std::string& what) {
    if (!binary_) {
      const std::string word = token();
      if (word.empty()) MeshPrecheckFailure::malformed(path_, what + " is truncated");
      if (!plainNumber(word, valueType.integer))
        MeshPrecheckFailure::malformed(path_, what + " holds '" + word + "', not a number");
      return valueType.integer ? std::strtoll(word.c_str(), nullptr, 10) : 0;
    }
    requireBytes(1, valueType, what);
    std::uint64_t bits = 0;
    for (std::size_t b = 0; b < valueType.bytes; ++b) {
      bits = (bits << 8U) | static_cast<unsigned char>(bytes_[position_ + b]);
    }
    position_ += valueType.bytes;
    if (!valueType.integer) return 0;
    if (valueType.isSigned && valueType.bytes < 8 && (bits >> (8U * valueType.bytes - 1U)) != 0) {
      return static_cast<long long>(bits) - (1LL << (8U * valueType.bytes));
    }
    return static_cast<long long>(bits);
  }

  void skipValues(std::uint64_t values, const ValueType& valueType, const std::string& what) {
    if (binary_) {
      requireBytes(values, valueType, what);
      position_ += static_cast<std::size_t>(values * valueType.bytes);
      return;
    }
    for (std::uint64_t i = 0; i < values; ++i) (void)value(valueType, what);
  }

  // An array may be followed by a METADATA block (INFORMATION, NAME, DATA lines), which ends at
  // an empty line.
  void skipMetadata() {
    const std::size_t before = position_;
    if (!startsWith(lower(token()), "metadata")) {
      position_ = before;
      return;
    }
    (void)line();
    while (position_ < bytes_.size()) {
      const std::string text = line();
      if (text.find_first_not_of(" \t\r") == std::string::npos) break;
      std::string first = text.substr(text.find_first_not_of(" \t"));
      first = lower(first.substr(0, first.find_first_of(" \t\r")));
      if (sectionKeyword(first))
        MeshPrecheckFailure::malformed(path_, "METADATA block holds a " + first + " section");
    }
  }

  // FIELD name arrays, then per array: name components tuples type, then the values. False when
  // an array has a type the walk does not model (VTK then reads what follows on its own).
  bool field() {
    (void)token();
    const std::uint64_t arrays = count("FIELD array");
    for (std::uint64_t a = 0; a < arrays; ++a) {
      const std::string name = token();
      if (name == "NULL_ARRAY") continue;
      const std::uint64_t components = count("FIELD component");
      const std::uint64_t tuples = count("FIELD tuple");
      const std::string typeName = lower(token());
      ValueType valueType;
      if (!lookupType(typeName, valueType)) {
        // String, bit and variant arrays are not modelled: VTK reads the rest on its own.
        if (typeName == "string" || typeName == "utf8_string" || typeName == "bit" ||
            typeName == "variant")
          return false;
        MeshPrecheckFailure::malformed(
            path_, "FIELD array " + name + " has unsupported type '" + typeName + "'");
      }
      if (components != 0 && tuples > UINT64_MAX / components)
        MeshPrecheckFailure::malformed(path_, "FIELD array too large");
      startData();
      skipValues(components * tuples, valueType, "FIELD array " + name);
      skipMetadata();
    }
    return true;
  }

  void points() {
    points_ = count("POINTS");
    const ValueType valueType = type("POINTS");
    if (points_ > UINT64_MAX / 3) MeshPrecheckFailure::malformed(path_, "POINTS count too large");
    startData();
    skipValues(points_ * 3, valueType, "POINTS");
    skipMetadata();
  }

  void requirePoint(long long id, const std::string& section) const {
    if (id < 0 || static_cast<std::uint64_t>(id) >= points_) {
      MeshPrecheckFailure::malformed(
          path_, section + " names point " + std::to_string(id) + " of " + std::to_string(points_));
    }
  }

  void cells(const std::string& keyword) {
    const std::string section = lower(keyword);
    const std::uint64_t first = count(section);
    const std::uint64_t second = count(section);
    if (majorVersion_ >= 5) {
      modernCells(section, first, second);
    } else {
      legacyCells(section, first, second);
    }
  }

  // Before version 5: `cellCount` cells in `size` int32 values, each its point count then ids.
  void legacyCells(const std::string& section, std::uint64_t cellCount, std::uint64_t size) {
    const ValueType int32{4, true, true};
    startData();
    if (binary_) requireBytes(size, int32, section);
    std::uint64_t used = 0;
    for (std::uint64_t c = 0; c < cellCount; ++c) {
      if (used >= size)
        MeshPrecheckFailure::malformed(path_, section + " holds fewer cells than it declares");
      const long long points = value(int32, section);
      ++used;
      if (points < 0 || static_cast<std::uint64_t>(points) > size - used) {
        MeshPrecheckFailure::malformed(path_, section + " cell of " + std::to_string(points) +
                                                  " points runs past the section");
      }
      for (long long p = 0; p < points; ++p) requirePoint(value(int32, section), section);
      used += static_cast<std::uint64_t>(points);
    }
    if (used != size)
      MeshPrecheckFailure::malformed(path_, section + " declares " + std::to_string(size) +
                                                " values but its cells use " +
                                                std::to_string(used));
    skipMetadata();
  }

  // From version 5: OFFSETS type (offsetCount values from 0 up to connectivitySize), then
  // CONNECTIVITY type (connectivitySize point ids).
  void modernCells(const std::string& section, std::uint64_t offsetCount,
                   std::uint64_t connectivitySize) {
    if (!startsWith(lower(token()), "offsets"))
      MeshPrecheckFailure::malformed(path_, section + " has no OFFSETS");
    const ValueType offsetType = type(section + " OFFSETS");
    if (!offsetType.integer)
      MeshPrecheckFailure::malformed(path_, section + " OFFSETS are not integers");
    startData();
    if (binary_) requireBytes(offsetCount, offsetType, section + " OFFSETS");
    long long previous = 0;
    for (std::uint64_t i = 0; i < offsetCount; ++i) {
      const long long offset = value(offsetType, section + " OFFSETS");
      if ((i == 0 && offset != 0) || offset < previous)
        MeshPrecheckFailure::malformed(path_, section + " OFFSETS do not rise from 0");
      previous = offset;
    }
    if (static_cast<std::uint64_t>(previous) != connectivitySize) {
      MeshPrecheckFailure::malformed(path_, section + " OFFSETS end at " +
                                                std::to_string(previous) + ", not at " +
                                                std::to_string(connectivitySize));
    }
    skipMetadata();
    if (!startsWith(lower(token()), "connectivity"))
      MeshPrecheckFailure::malformed(path_, section + " has no CONNECTIVITY");
    const ValueType idType = type(section + " CONNECTIVITY");
    if (!idType.integer)
      MeshPrecheckFailure::malformed(path_, section + " CONNECTIVITY is not integers");
    startData();
    if (binary_) requireBytes(connectivitySize, idType, section + " CONNECTIVITY");
    for (std::uint64_t i = 0; i < connectivitySize; ++i)
      requirePoint(value(idType, section), section);
    skipMetadata();
  }

  std::string bytes_;
  std::string path_;
  std::size_t position_ = 0;
  int majorVersion_ = 0;
  bool binary_ = false;
  std::uint64_t points_ = 0;
};

}  // namespace

void VtkLegacyPrecheck::check(const std::string& path) {
  std::ifstream stream(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
  Walker(std::move(bytes), path).walk();
}

}  // namespace diaphane
