#include "io/volume/NrrdReader.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <optional>

#include "io/volume/FileBytes.h"
#include "io/volume/GzipInflater.h"
#include "io/volume/NrrdHeader.h"
#include "io/volume/ScalarType.h"
#include "io/volume/VoxelConverter.h"
#include "model/LoadError.h"
#include "util/MemoryBudget.h"
#include "util/Text.h"

namespace diaphane {
namespace {

using text::lower;
using text::trim;

constexpr std::uint64_t kMaxHeaderBytes = 1 << 20;

[[noreturn]] void malformed(const std::string& file, const std::string& reason) {
  throw LoadError(Diagnostic::of<DiagnosticCode::Malformed>(file, {"reason", reason}));
}

ScalarType parseType(const std::string& raw, const std::string& file) {
  const std::string t = lower(raw);
  static const std::map<std::string, ScalarType> types = {
      {"signed char", ScalarType::Int8},
      {"int8", ScalarType::Int8},
      {"int8_t", ScalarType::Int8},
      {"uchar", ScalarType::UInt8},
      {"unsigned char", ScalarType::UInt8},
      {"uint8", ScalarType::UInt8},
      {"uint8_t", ScalarType::UInt8},
      {"short", ScalarType::Int16},
      {"short int", ScalarType::Int16},
      {"signed short", ScalarType::Int16},
      {"signed short int", ScalarType::Int16},
      {"int16", ScalarType::Int16},
      {"int16_t", ScalarType::Int16},
      {"ushort", ScalarType::UInt16},
      {"unsigned short", ScalarType::UInt16},
      {"unsigned short int", ScalarType::UInt16},
      {"uint16", ScalarType::UInt16},
      {"uint16_t", ScalarType::UInt16},
      {"int", ScalarType::Int32},
      {"signed int", ScalarType::Int32},
      {"int32", ScalarType::Int32},
      {"int32_t", ScalarType::Int32},
      {"uint", ScalarType::UInt32},
      {"unsigned int", ScalarType::UInt32},
      {"uint32", ScalarType::UInt32},
      {"uint32_t", ScalarType::UInt32},
      {"longlong", ScalarType::Int64},
      {"long long", ScalarType::Int64},
      {"long long int", ScalarType::Int64},
      {"signed long long", ScalarType::Int64},
      {"signed long long int", ScalarType::Int64},
      {"int64", ScalarType::Int64},
      {"int64_t", ScalarType::Int64},
      {"ulonglong", ScalarType::UInt64},
      {"unsigned long long", ScalarType::UInt64},
      {"unsigned long long int", ScalarType::UInt64},
      {"uint64", ScalarType::UInt64},
      {"uint64_t", ScalarType::UInt64},
      {"float", ScalarType::Float32},
      {"double", ScalarType::Float64}};
  const auto it = types.find(t);
  if (it == types.end()) {
    throw LoadError(Diagnostic::of<DiagnosticCode::UnsupportedPixelData>(
        file, {"reason", "NRRD type '" + raw + "' is not supported"}));
  }
  return it->second;
}

std::int64_t parseInteger(const std::string& word, const std::string& file, const char* what) {
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(word.c_str(), &end, 10);
  if (end == word.c_str() || *end != '\0' || errno == ERANGE) {
    malformed(file, std::string("bad ") + what + " '" + word + "'");
  }
  return value;
}

// A whole decimal int, or `fallback` for an empty, partial or out-of-range word (atoi's overflow
// is undefined).
int intOr(const std::string& word, int fallback) {
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(word.c_str(), &end, 10);
  if (end == word.c_str() || *end != '\0' || errno == ERANGE || value < INT_MIN ||
      value > INT_MAX) {
    return fallback;
  }
  return static_cast<int>(value);
}

double parseNumber(const std::string& word) {
  char* end = nullptr;
  const double value = std::strtod(word.c_str(), &end);
  if (end == word.c_str()) return std::numeric_limits<double>::quiet_NaN();
  return value;
}

// Row signs taking the file's space to LPS; sets `anatomical` false for non-anatomical spaces.
glm::dvec3 spaceToLps(const std::string& rawSpace, bool& anatomical, const std::string& file) {
  const std::string s = lower(rawSpace);
  anatomical = true;
  if (s == "left-posterior-superior" || s == "lps") return {1, 1, 1};
  if (s == "right-anterior-superior" || s == "ras") return {-1, -1, 1};
  if (s == "left-anterior-superior" || s == "las") return {1, -1, 1};
  if (s == "right-posterior-superior" || s == "rps") return {-1, 1, 1};
  if (s == "scanner-xyz" || s == "3d-right-handed" || s == "3d-left-handed" || s.empty()) {
    anatomical = false;
    return {1, 1, 1};
  }
  throw LoadError(Diagnostic::of<DiagnosticCode::UnsupportedPixelData>(
      file, {"reason", "NRRD space '" + rawSpace + "' is not supported"}));
}

// Completes the columns of an image with fewer than three spatial axes.
glm::dvec3 perpendicular(const glm::dvec3& a, const glm::dvec3& b) {
  glm::dvec3 n = glm::cross(a, b);
  if (glm::length(n) < 1e-12) n = glm::cross(a, glm::dvec3(0, 0, 1));
  if (glm::length(n) < 1e-12) n = glm::cross(a, glm::dvec3(0, 1, 0));
  return glm::length(n) < 1e-12 ? glm::dvec3(0, 0, 1) : glm::normalize(n);
}

struct Layout {
  std::vector<std::int64_t> sizes;
  std::vector<int> spatialAxes;  // up to 3, in axis order
  glm::dmat4 indexToPatient{1.0};
  glm::ivec3 dims{1};
  std::array<std::uint64_t, 3> strides{0, 0, 0};
  std::uint64_t totalElements = 0;
  std::uint64_t lastElement = 0;  // largest element index that is gathered
};

Layout layoutOf(const NrrdHeader& h, const std::string& file, Diagnostics& diagnostics) {
  Layout layout;
  if (!h.has("dimension")) malformed(file, "no 'dimension' field");
  const std::int64_t dimension = parseInteger(h.field("dimension"), file, "dimension");
  if (dimension < 1 || dimension > 16) malformed(file, "dimension must be in 1..16");
  const auto sizeWords = NrrdHeader::words(h.field("sizes"));
  if (static_cast<std::int64_t>(sizeWords.size()) != dimension) {
    malformed(file, "'sizes' does not have 'dimension' entries");
  }
  for (const auto& w : sizeWords) {
    const std::int64_t n = parseInteger(w, file, "size");
    if (n <= 0) malformed(file, "size " + w + " is not positive");
    layout.sizes.push_back(n);
  }
  const auto axisCount = static_cast<std::size_t>(dimension);

  // Which axes are spatial, and their columns in the file's space.
  std::vector<std::optional<glm::dvec3>> columns(axisCount);
  glm::dvec3 origin(0.0);
  bool oriented = false;
  bool anatomical = false;
  glm::dvec3 toLps(1.0);
  if (h.has("space") || h.has("space dimension")) {
    toLps = spaceToLps(h.field("space"), anatomical, file);
    if (h.has("space dimension") && h.field("space dimension") != "3") {
      throw LoadError(Diagnostic::of<DiagnosticCode::UnsupportedPixelData>(
          file, {"reason", "only 3D NRRD spaces are supported"}));
    }
  }
  if (h.has("space directions")) {
    const auto vectors = NrrdHeader::parseVectors(h.field("space directions"), file);
    if (vectors.size() != axisCount) malformed(file, "'space directions' count != dimension");
    for (std::size_t a = 0; a < axisCount; ++a) {
      if (!vectors[a]) continue;
      if (vectors[a]->size() != 3) malformed(file, "space direction is not a 3-vector");
      const glm::dvec3 v((*vectors[a])[0], (*vectors[a])[1], (*vectors[a])[2]);
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
        malformed(file, "space direction is not finite");
      }
      columns[a] = v;
    }
    oriented = true;
    if (h.has("space origin")) {
      const auto o = NrrdHeader::parseVectors(h.field("space origin"), file);
      if (o.size() != 1 || !o[0] || o[0]->size() != 3) malformed(file, "bad 'space origin'");
      origin = {(*o[0])[0], (*o[0])[1], (*o[0])[2]};
      if (!std::isfinite(origin.x) || !std::isfinite(origin.y) || !std::isfinite(origin.z)) {
        malformed(file, "'space origin' is not finite");
      }
    }
  } else {
    const auto kinds = NrrdHeader::words(lower(h.field("kinds")));
    const auto spacings = NrrdHeader::words(h.field("spacings"));
    for (std::size_t a = 0; a < axisCount; ++a) {
      const bool spatialKind = kinds.size() != axisCount || kinds[a] == "domain" ||
                               kinds[a] == "space" || kinds[a] == "???";
      if (!spatialKind) continue;
      double spacing = a < spacings.size() ? parseNumber(spacings[a]) : 1.0;
      if (!std::isfinite(spacing) || spacing == 0.0) spacing = 1.0;
      glm::dvec3 v(0.0);
      const std::size_t spatialIndex = static_cast<std::size_t>(
          std::count_if(columns.begin(), columns.begin() + static_cast<std::ptrdiff_t>(a),
                        [](const auto& c) { return c.has_value(); }));
      if (spatialIndex < 3) v[static_cast<int>(spatialIndex)] = std::abs(spacing);
      columns[a] = v;
    }
    diagnostics.warn(Diagnostic::of<DiagnosticCode::GeometryMismatch>(
        file, {"reason", "no space directions; orientation unknown, spacings used"}));
  }
  if (oriented && !anatomical) {
    diagnostics.warn(Diagnostic::of<DiagnosticCode::GeometryMismatch>(
        file, {"reason", "space '" + h.field("space") + "' is not anatomical; taken as LPS"}));
  }

  std::vector<std::uint64_t> strides(axisCount);
  std::uint64_t stride = 1;
  bool extra = false;
  for (std::size_t a = 0; a < axisCount; ++a) {
    strides[a] = stride;
    stride = MemoryBudget::checkedProduct({stride, static_cast<std::uint64_t>(layout.sizes[a])},
                                          file, "voxel count");
    if (columns[a] && layout.spatialAxes.size() < 3) {
      layout.spatialAxes.push_back(static_cast<int>(a));
    } else if (layout.sizes[a] > 1) {
      extra = true;
    }
  }
  layout.totalElements = stride;
  if (layout.spatialAxes.empty()) malformed(file, "no spatial axis");
  if (extra) {
    diagnostics.warn(Diagnostic::of<DiagnosticCode::UnsupportedPixelData>(
        file, {"reason",
               "image has non-spatial axes (components, layers or time); only "
               "their first element is read"}));
  }

  std::array<glm::dvec3, 3> cols{glm::dvec3(0), glm::dvec3(0), glm::dvec3(0)};
  for (std::size_t s = 0; s < layout.spatialAxes.size(); ++s) {
    const auto a = static_cast<std::size_t>(layout.spatialAxes[s]);
    if (layout.sizes[a] > std::numeric_limits<int>::max()) {
      throw LoadError(Diagnostic::of<DiagnosticCode::SizeOverBudget>(
          file, {"what", "an axis"}, {"size", std::to_string(layout.sizes[a]) + " voxels"},
          {"limit", std::to_string(std::numeric_limits<int>::max()) + " voxels"}));
    }
    layout.dims[static_cast<int>(s)] = static_cast<int>(layout.sizes[a]);
    layout.strides[s] = strides[a];
    cols[s] = *columns[a];
    layout.lastElement += static_cast<std::uint64_t>(layout.sizes[a] - 1) * strides[a];
  }
  if (layout.spatialAxes.size() == 1) {
    cols[1] = perpendicular(cols[0], glm::dvec3(0, 0, 1));
    cols[2] = perpendicular(cols[0], cols[1]);
  } else if (layout.spatialAxes.size() == 2) {
    cols[2] = perpendicular(cols[0], cols[1]);
  }
  glm::dmat4 m(1.0);
  for (int c = 0; c < 3; ++c) m[c] = glm::dvec4(cols[static_cast<std::size_t>(c)] * toLps, 0.0);
  m[3] = glm::dvec4(origin * toLps, 1.0);
  if (std::abs(glm::determinant(glm::dmat3(m))) < 1e-12) {
    malformed(file, "space directions are degenerate");
  }
  layout.indexToPatient = m;
  return layout;
}

std::string dataFilePath(const NrrdHeader& h, const std::string& headerPath, bool& detached) {
  std::string name = h.has("data file") ? h.field("data file") : h.field("datafile");
  detached = !name.empty();
  if (!detached) return headerPath;
  if (name.rfind("LIST", 0) == 0 || NrrdHeader::words(name).size() > 1) {
    throw LoadError(Diagnostic::of<DiagnosticCode::UnsupportedPixelData>(
        headerPath, {"reason", "NRRD data file lists and patterns are not supported"}));
  }
  if (name[0] == '/') return name;
  return FileBytes::directoryOf(headerPath) + name;
}

// Offset after `lines` newline characters from `offset`.
std::uint64_t skipLines(const std::string& path, std::uint64_t offset, std::int64_t lines) {
  if (lines <= 0) return offset;
  const std::uint64_t size = FileBytes::size(path);
  std::uint64_t position = offset;
  std::int64_t seen = 0;
  while (seen < lines && position < size) {
    const std::uint64_t chunk = std::min<std::uint64_t>(65536, size - position);
    const auto bytes = FileBytes::read(path, position, chunk, "line skip");
    for (std::size_t i = 0; i < bytes.size(); ++i) {
      if (bytes[i] == '\n' && ++seen == lines) return position + i + 1;
    }
    position += chunk;
  }
  throw LoadError(Diagnostic::of<DiagnosticCode::Truncated>(
      path, {"what", "line skip"}, {"expected", std::to_string(lines) + " lines"},
      {"actual", std::to_string(seen) + " lines"}));
}

std::vector<unsigned char> parseAscii(const std::vector<unsigned char>& text, std::uint64_t count,
                                      const std::string& file) {
  // At least one character per value: refuse before allocating.
  MemoryBudget::requireBytesPresent(count, text.size(), file, "ascii voxel data");
  MemoryBudget::require(count * sizeof(double), file, "ascii voxel data");
  std::vector<unsigned char> out(static_cast<std::size_t>(count * sizeof(double)));
  std::string word;
  std::uint64_t n = 0;
  std::size_t i = 0;
  while (n < count) {
    while (i < text.size() && (std::isspace(text[i]) != 0 || text[i] == ',')) ++i;
    if (i >= text.size()) break;
    word.clear();
    while (i < text.size() && std::isspace(text[i]) == 0 && text[i] != ',') {
      word += static_cast<char>(text[i++]);
    }
    const double value = parseNumber(word);
    if (std::isnan(value) && lower(word) != "nan")
      malformed(file, "bad ascii value '" + word + "'");
    const auto bits = std::bit_cast<std::array<unsigned char, sizeof(double)>>(value);
    std::copy(bits.begin(), bits.end(),
              out.begin() + static_cast<std::ptrdiff_t>(n * sizeof(double)));
    ++n;
  }
  if (n < count) {
    throw LoadError(Diagnostic::of<DiagnosticCode::Truncated>(
        file, {"what", "ascii voxel data"}, {"expected", std::to_string(count) + " values"},
        {"actual", std::to_string(n) + " values"}));
  }
  return out;
}

NrrdHeader readHeader(const std::string& path) {
  const std::uint64_t size = FileBytes::size(path);
  const auto prefix = FileBytes::readPrefix(path, kMaxHeaderBytes);
  const std::string text(prefix.begin(), prefix.end());
  return NrrdHeader::parse(text, path, size <= kMaxHeaderBytes);
}

}  // namespace

Volume NrrdReader::read(const std::string& path, Diagnostics& diagnostics,
                        const LoadOptions& options) {
  options.report(0.0, path);
  const NrrdHeader h = readHeader(path);
  if (!h.has("type")) malformed(path, "no 'type' field");
  const ScalarType type = parseType(h.field("type"), path);
  const Layout layout = layoutOf(h, path, diagnostics);
  const std::uint64_t elementSize = scalarTypeSize(type);
  const std::uint64_t totalBytes =
      MemoryBudget::checkedProduct({layout.totalElements, elementSize}, path, "voxel data");
  (void)MemoryBudget::checkedProduct(
      {static_cast<std::uint64_t>(layout.dims.x), static_cast<std::uint64_t>(layout.dims.y),
       static_cast<std::uint64_t>(layout.dims.z), 2},
      path, "int16 volume");
  const std::uint64_t neededBytes = (layout.lastElement + 1) * elementSize;

  bool swap = false;
  if (elementSize > 1) {
    const std::string endian = lower(h.field("endian"));
    if (endian != "little" && endian != "big" && !endian.empty()) {
      malformed(path, "endian must be little or big");
    }
    const bool big = endian == "big";
    swap = big != (std::endian::native == std::endian::big);
  }

  bool detached = false;
  const std::string dataPath = dataFilePath(h, path, detached);
  std::uint64_t offset = 0;
  if (!detached) {
    if (!h.dataOffset()) malformed(path, "no empty line between header and data");
    offset = *h.dataOffset();
  }
  const std::int64_t lineSkip =
      h.has("line skip") ? parseInteger(h.field("line skip"), path, "line skip") : 0;
  const std::int64_t byteSkip =
      h.has("byte skip") ? parseInteger(h.field("byte skip"), path, "byte skip") : 0;
  if (byteSkip < -1) malformed(path, "byte skip below -1");
  offset = skipLines(dataPath, offset, lineSkip);
  const std::uint64_t dataFileSize = FileBytes::size(dataPath);
  const std::uint64_t available = dataFileSize > offset ? dataFileSize - offset : 0;

  const std::string encoding = lower(h.has("encoding") ? h.field("encoding") : "raw");
  std::vector<unsigned char> data;
  ScalarType dataType = type;
  bool dataSwap = swap;
  if (encoding == "raw") {
    std::uint64_t start = offset;
    if (byteSkip == -1) {
      MemoryBudget::requireBytesPresent(totalBytes, available, dataPath, "voxel data");
      start = dataFileSize - totalBytes;
    } else {
      start += static_cast<std::uint64_t>(byteSkip);
      const std::uint64_t left = dataFileSize > start ? dataFileSize - start : 0;
      MemoryBudget::requireBytesPresent(totalBytes, left, dataPath, "voxel data");
    }
    data = FileBytes::read(dataPath, start, neededBytes, "voxel data");
  } else if (encoding == "gzip" || encoding == "gz") {
    if (byteSkip < 0) malformed(path, "byte skip -1 is only valid for raw encoding");
    const auto compressed = FileBytes::read(dataPath, offset, available, "compressed voxel data");
    GzipInflater::requirePlausible(static_cast<std::uint64_t>(byteSkip) + totalBytes,
                                   compressed.size(), dataPath, "voxel data");
    GzipInflater inflater(compressed.data(), compressed.size(), dataPath);
    inflater.skip(static_cast<std::uint64_t>(byteSkip), "byte skip");
    data = inflater.readVector(neededBytes, "voxel data");
  } else if (encoding == "ascii" || encoding == "text" || encoding == "txt") {
    const auto text = FileBytes::read(dataPath, offset, available, "ascii voxel data");
    data = parseAscii(text, layout.lastElement + 1, dataPath);
    dataType = ScalarType::Float64;
    dataSwap = false;
  } else {
    throw LoadError(Diagnostic::of<DiagnosticCode::UnsupportedPixelData>(
        path, {"reason", "NRRD encoding '" + encoding + "' is not supported"}));
  }
  options.report(0.7, path);

  std::uint64_t clamped = 0;
  auto voxels = VoxelConverter::toInt16(data.data(), data.size(), dataType, dataSwap, layout.dims,
                                        layout.strides, {}, dataPath, clamped);
  VoxelConverter::reportClamped(clamped, path, diagnostics);
  Volume volume(layout.dims, layout.indexToPatient, std::move(voxels));
  volume.info.sourceFormat = "NRRD";
  volume.info.valueUnit = "";
  volume.info.fileCount = detached ? 2 : 1;
  options.report(1.0, path);
  return volume;
}

std::vector<LabelDescription> NrrdReader::readLabelDescriptions(const std::string& path,
                                                                Diagnostics& diagnostics) {
  const NrrdHeader h = readHeader(path);
  struct Fields {
    std::map<std::string, std::string> values;
  };
  std::map<int, Fields> segments;
  for (const auto& [key, value] : h.keyValues()) {
    if (key.rfind("Segment", 0) != 0) continue;
    std::size_t i = 7;
    while (i < key.size() && std::isdigit(static_cast<unsigned char>(key[i])) != 0) ++i;
    if (i == 7 || i >= key.size() || key[i] != '_' || i - 7 > 6) continue;
    const int index = std::stoi(key.substr(7, i - 7));
    segments[index].values[key.substr(i + 1)] = value;
  }
  std::vector<LabelDescription> result;
  int skippedLayers = 0;
  for (const auto& segment : segments) {
    // Not a structured binding: clang 14 cannot capture one in a lambda.
    const int index = segment.first;
    const Fields& fields = segment.second;
    const auto get = [&fields](const char* name) {
      const auto it = fields.values.find(name);
      return it == fields.values.end() ? std::string() : it->second;
    };
    LabelDescription label;
    label.name = get("Name");
    const std::string value = get("LabelValue");
    const std::string layer = get("Layer");
    // A label value or layer that is not an int leaves the segment out, like another layer.
    label.value = value.empty() ? index + 1 : intOr(value, -1);
    const int layerIndex = layer.empty() ? (value.empty() ? index : 0) : intOr(layer, -1);
    if (label.value < 0) {
      diagnostics.warn(Diagnostic::of<DiagnosticCode::Malformed>(
          path, {"reason", "Segment" + std::to_string(index) + "_LabelValue '" + value +
                               "' is not a label value"}));
      continue;
    }
    const auto rgb = NrrdHeader::words(get("Color"));
    if (rgb.size() == 3) {
      const glm::dvec3 c(parseNumber(rgb[0]), parseNumber(rgb[1]), parseNumber(rgb[2]));
      if (std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z)) {
        label.color = glm::clamp(glm::vec3(c), glm::vec3(0.0F), glm::vec3(1.0F));
        label.hasColor = true;
      }
    }
    // Terminology: context~category~type~typeModifier~...; each part scheme^code^meaning.
    const std::string terminology = get("Terminology");
    if (!terminology.empty()) {
      std::vector<std::string> parts;
      std::size_t start = 0;
      while (true) {
        const std::size_t tilde = terminology.find('~', start);
        parts.push_back(terminology.substr(start, tilde - start));
        if (tilde == std::string::npos) break;
        start = tilde + 1;
      }
      if (parts.size() > 2) {
        const std::string& type = parts[2];
        const auto caret = type.find('^');
        const auto caret2 = caret == std::string::npos ? caret : type.find('^', caret + 1);
        if (caret != std::string::npos && caret > 0 && caret2 != std::string::npos &&
            caret2 > caret + 1) {
          label.terminologyCode =
              type.substr(0, caret) + ":" + type.substr(caret + 1, caret2 - caret - 1);
        }
      }
    }
    if (layerIndex != 0) {
      ++skippedLayers;
      continue;
    }
    result.push_back(std::move(label));
  }
  if (skippedLayers > 0) {
    diagnostics.warn(Diagnostic::of<DiagnosticCode::UnsupportedPixelData>(
        path, {"reason", std::to_string(skippedLayers) +
                             " segment(s) on layers other than 0 were left out"}));
  }
  return result;
}

}  // namespace diaphane
