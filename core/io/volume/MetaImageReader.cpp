#include "io/volume/MetaImageReader.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

#include "io/volume/FileBytes.h"
#include "io/volume/GzipInflater.h"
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

struct MetaHeader {
  std::map<std::string, std::string> fields;  // lower-case key -> value
  std::uint64_t dataOffset = 0;               // after the ElementDataFile line
  [[nodiscard]] bool has(const char* key) const { return fields.count(key) > 0; }
  [[nodiscard]] std::string get(const char* key) const {
    const auto it = fields.find(key);
    return it == fields.end() ? std::string() : it->second;
  }
};

MetaHeader parseHeader(const std::string& text, const std::string& file) {
  MetaHeader h;
  std::size_t position = 0;
  bool sawDataFile = false;
  while (position < text.size()) {
    const std::size_t end = text.find('\n', position);
    const std::string line =
        trim(text.substr(position, end == std::string::npos ? std::string::npos : end - position));
    position = end == std::string::npos ? text.size() : end + 1;
    if (line.empty() || line[0] == '#') continue;
    const auto equals = line.find('=');
    if (equals == std::string::npos) malformed(file, "header line without '='");
    const std::string key = lower(trim(line.substr(0, equals)));
    h.fields[key] = trim(line.substr(equals + 1));
    if (key == "elementdatafile") {
      sawDataFile = true;
      if (end == std::string::npos && lower(h.fields[key]) == "local") {
        malformed(file, "no data after 'ElementDataFile = LOCAL'");
      }
      break;
    }
  }
  if (!sawDataFile) malformed(file, "no ElementDataFile (or header too long)");
  h.dataOffset = position;
  return h;
}

std::vector<double> numbers(const std::string& value, const std::string& file, const char* key) {
  std::vector<double> result;
  std::istringstream stream(value);
  std::string word;
  while (stream >> word) {
    char* endPtr = nullptr;
    const double v = std::strtod(word.c_str(), &endPtr);
    if (endPtr == word.c_str() || *endPtr != '\0' || !std::isfinite(v)) {
      malformed(file, std::string("bad number '") + word + "' in " + key);
    }
    result.push_back(v);
  }
  return result;
}

bool isTrue(const std::string& value) {
  const std::string v = lower(value);
  return v == "true" || v == "1" || v == "yes";
}

ScalarType parseType(const std::string& raw, const std::string& file) {
  static const std::map<std::string, ScalarType> types = {
      {"MET_CHAR", ScalarType::Int8},       {"MET_UCHAR", ScalarType::UInt8},
      {"MET_SHORT", ScalarType::Int16},     {"MET_USHORT", ScalarType::UInt16},
      {"MET_INT", ScalarType::Int32},       {"MET_UINT", ScalarType::UInt32},
      {"MET_LONG", ScalarType::Int32},      {"MET_ULONG", ScalarType::UInt32},
      {"MET_LONG_LONG", ScalarType::Int64}, {"MET_ULONG_LONG", ScalarType::UInt64},
      {"MET_FLOAT", ScalarType::Float32},   {"MET_DOUBLE", ScalarType::Float64}};
  const auto it = types.find(raw);
  if (it == types.end()) {
    throw LoadError(Diagnostic::of<DiagnosticCode::UnsupportedPixelData>(
        file, {"reason", "MetaImage ElementType '" + raw + "' is not supported"}));
  }
  return it->second;
}

}  // namespace

Volume MetaImageReader::read(const std::string& path, Diagnostics& diagnostics,
                             const LoadOptions& options) {
  options.report(0.0, path);
  const auto prefix = FileBytes::readPrefix(path, kMaxHeaderBytes);
  const MetaHeader h = parseHeader(std::string(prefix.begin(), prefix.end()), path);
  if (h.has("objecttype") && lower(h.get("objecttype")) != "image") {
    malformed(path, "ObjectType is not Image");
  }
  const auto ndimsValues = numbers(h.get("ndims"), path, "NDims");
  if (ndimsValues.size() != 1 || ndimsValues[0] < 1 || ndimsValues[0] > 4 ||
      ndimsValues[0] != std::floor(ndimsValues[0])) {
    malformed(path, "NDims must be 1..4");
  }
  const auto ndims = static_cast<std::size_t>(ndimsValues[0]);
  const auto dimSize = numbers(h.get("dimsize"), path, "DimSize");
  if (dimSize.size() != ndims) malformed(path, "DimSize does not have NDims entries");
  std::vector<std::uint64_t> sizes;
  for (const double d : dimSize) {
    if (d < 1 || d != std::floor(d)) malformed(path, "DimSize entries must be positive integers");
    if (d > std::numeric_limits<int>::max()) {
      throw LoadError(Diagnostic::of<DiagnosticCode::SizeOverBudget>(
          path, {"what", "an axis"}, {"size", std::to_string(d) + " voxels"},
          {"limit", std::to_string(std::numeric_limits<int>::max()) + " voxels"}));
    }
    sizes.push_back(static_cast<std::uint64_t>(d));
  }
  const ScalarType type = parseType(h.get("elementtype"), path);
  std::uint64_t channels = 1;
  if (h.has("elementnumberofchannels")) {
    const auto c = numbers(h.get("elementnumberofchannels"), path, "ElementNumberOfChannels");
    if (c.size() != 1 || c[0] < 1 || c[0] > 1e6 || c[0] != std::floor(c[0])) {
      malformed(path, "bad ElementNumberOfChannels");
    }
    channels = static_cast<std::uint64_t>(c[0]);
  }
  if (channels > 1 || (ndims == 4 && sizes[3] > 1)) {
    diagnostics.warn(Diagnostic::of<DiagnosticCode::UnsupportedPixelData>(
        path, {"reason",
               "multi-channel or 4D image; only the first channel and volume "
               "are read"}));
  }

  // Geometry.
  std::vector<double> spacing(ndims, 1.0);
  const char* spacingKey = h.has("elementspacing") ? "elementspacing" : "elementsize";
  if (h.has(spacingKey)) {
    spacing = numbers(h.get(spacingKey), path, "ElementSpacing");
    if (spacing.size() != ndims) malformed(path, "ElementSpacing does not have NDims entries");
  }
  std::vector<double> offset(ndims, 0.0);
  for (const char* key : {"offset", "position", "origin"}) {
    if (h.has(key)) {
      offset = numbers(h.get(key), path, "Offset");
      if (offset.size() != ndims) malformed(path, "Offset does not have NDims entries");
      break;
    }
  }
  std::vector<double> matrix;
  for (const char* key : {"transformmatrix", "rotation", "orientation"}) {
    if (h.has(key)) {
      matrix = numbers(h.get(key), path, "TransformMatrix");
      if (matrix.size() != ndims * ndims) malformed(path, "TransformMatrix is not NDims x NDims");
      break;
    }
  }
  const std::size_t spatial = std::min<std::size_t>(ndims, 3);
  glm::dmat4 m(1.0);
  for (std::size_t c = 0; c < spatial; ++c) {
    glm::dvec3 direction(0.0);
    if (matrix.empty()) {
      direction[static_cast<int>(c)] = 1.0;
    } else {
      for (std::size_t r = 0; r < spatial; ++r)
        direction[static_cast<int>(r)] = matrix[c * ndims + r];
    }
    m[static_cast<int>(c)] = glm::dvec4(direction * spacing[c], 0.0);
  }
  for (std::size_t r = 0; r < spatial; ++r) m[3][static_cast<int>(r)] = offset[r];
  if (std::abs(glm::determinant(glm::dmat3(m))) < 1e-12) {
    malformed(path, "TransformMatrix or ElementSpacing is degenerate");
  }

  const glm::ivec3 dims(static_cast<int>(sizes[0]), spatial > 1 ? static_cast<int>(sizes[1]) : 1,
                        spatial > 2 ? static_cast<int>(sizes[2]) : 1);
  const std::uint64_t elementSize = scalarTypeSize(type);
  std::uint64_t totalElements = channels;
  for (const std::uint64_t s : sizes) {
    totalElements = MemoryBudget::checkedProduct({totalElements, s}, path, "voxel count");
  }
  const std::uint64_t totalBytes =
      MemoryBudget::checkedProduct({totalElements, elementSize}, path, "voxel data");
  (void)MemoryBudget::checkedProduct(
      {static_cast<std::uint64_t>(dims.x), static_cast<std::uint64_t>(dims.y),
       static_cast<std::uint64_t>(dims.z), 2},
      path, "int16 volume");
  const std::array<std::uint64_t, 3> strides{
      channels, channels * static_cast<std::uint64_t>(dims.x),
      channels * static_cast<std::uint64_t>(dims.x) * static_cast<std::uint64_t>(dims.y)};
  const std::uint64_t neededBytes = (static_cast<std::uint64_t>(dims.x - 1) * strides[0] +
                                     static_cast<std::uint64_t>(dims.y - 1) * strides[1] +
                                     static_cast<std::uint64_t>(dims.z - 1) * strides[2] + 1) *
                                    elementSize;

  // Data source.
  const std::string dataFile = h.get("elementdatafile");
  std::string dataPath = path;
  std::uint64_t dataOffset = h.dataOffset;
  if (lower(dataFile) != "local") {
    if (dataFile.rfind("LIST", 0) == 0 || dataFile.find(' ') != std::string::npos ||
        dataFile.find('%') != std::string::npos) {
      throw LoadError(Diagnostic::of<DiagnosticCode::UnsupportedPixelData>(
          path, {"reason", "MetaImage data file lists and patterns are not supported"}));
    }
    dataPath = dataFile[0] == '/' ? dataFile : FileBytes::directoryOf(path) + dataFile;
    dataOffset = 0;
  }
  const std::uint64_t dataFileSize = FileBytes::size(dataPath);
  double headerSize = 0;
  if (h.has("headersize")) {
    const auto hs = numbers(h.get("headersize"), path, "HeaderSize");
    if (hs.size() != 1 || hs[0] < -1 || hs[0] != std::floor(hs[0]))
      malformed(path, "bad HeaderSize");
    headerSize = hs[0];
  }
  const bool compressed = isTrue(h.get("compresseddata"));
  const std::string msbKey =
      h.has("binarydatabyteordermsb") ? "binarydatabyteordermsb" : "elementbyteordermsb";
  const bool msb = isTrue(h.get(msbKey.c_str()));
  const bool swap = msb != (std::endian::native == std::endian::big);

  std::vector<unsigned char> data;
  if (!compressed) {
    std::uint64_t start = dataOffset;
    if (headerSize < 0) {
      MemoryBudget::requireBytesPresent(totalBytes, dataFileSize, dataPath, "voxel data");
      start = dataFileSize - totalBytes;
    } else {
      start += static_cast<std::uint64_t>(headerSize);
    }
    const std::uint64_t available = dataFileSize > start ? dataFileSize - start : 0;
    MemoryBudget::requireBytesPresent(totalBytes, available, dataPath, "voxel data");
    data = FileBytes::read(dataPath, start, neededBytes, "voxel data");
  } else {
    std::uint64_t start =
        dataOffset + (headerSize > 0 ? static_cast<std::uint64_t>(headerSize) : 0);
    std::uint64_t available = dataFileSize > start ? dataFileSize - start : 0;
    if (h.has("compresseddatasize")) {
      const auto cs = numbers(h.get("compresseddatasize"), path, "CompressedDataSize");
      if (cs.size() != 1 || cs[0] < 0 || cs[0] != std::floor(cs[0])) {
        malformed(path, "bad CompressedDataSize");
      }
      const auto declared = static_cast<std::uint64_t>(cs[0]);
      MemoryBudget::requireBytesPresent(declared, available, dataPath, "compressed voxel data");
      available = declared;
    }
    const auto bytes = FileBytes::read(dataPath, start, available, "compressed voxel data");
    GzipInflater::requirePlausible(totalBytes, bytes.size(), dataPath, "voxel data");
    data = GzipInflater::inflate(bytes.data(), bytes.size(), neededBytes, dataPath, "voxel data");
  }
  options.report(0.7, path);

  std::uint64_t clamped = 0;
  auto voxels = VoxelConverter::toInt16(data.data(), data.size(), type, swap, dims, strides, {},
                                        dataPath, clamped);
  VoxelConverter::reportClamped(clamped, path, diagnostics);
  Volume volume(dims, m, std::move(voxels));
  volume.info.sourceFormat = "MetaImage";
  volume.info.valueUnit = "";
  if (h.get("modality") == "MET_MOD_CT") volume.info.modality = "CT";
  if (h.get("modality") == "MET_MOD_MR") volume.info.modality = "MR";
  volume.info.fileCount = dataPath == path ? 1 : 2;
  options.report(1.0, path);
  return volume;
}

}  // namespace diaphane
