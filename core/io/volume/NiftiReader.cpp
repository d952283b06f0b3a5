#include "io/volume/NiftiReader.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "io/volume/FileBytes.h"
#include "io/volume/GzipInflater.h"
#include "io/volume/ScalarType.h"
#include "io/volume/VoxelConverter.h"
#include "model/LoadError.h"
#include "util/MemoryBudget.h"

namespace diaphane {
namespace {

constexpr std::size_t kNifti1HeaderSize = 348;
constexpr std::size_t kNifti2HeaderSize = 540;

// Reads little/big endian fields of the header buffer.
class HeaderView {
 public:
  HeaderView(const unsigned char* bytes, bool swap) : bytes_(bytes), swap_(swap) {}
  template <typename T>
  [[nodiscard]] T get(std::size_t offset) const {
    std::array<unsigned char, sizeof(T)> raw{};
    std::memcpy(raw.data(), bytes_ + offset, sizeof(T));
    if (swap_) std::reverse(raw.begin(), raw.end());
    return std::bit_cast<T>(raw);
  }
  [[nodiscard]] const unsigned char* bytes() const { return bytes_; }

 private:
  const unsigned char* bytes_;
  bool swap_;
};

struct NiftiHeader {
  int version = 1;
  bool swap = false;
  std::array<std::int64_t, 8> dim{};
  std::array<double, 8> pixdim{};
  int datatype = 0;
  double voxOffset = 0;
  double sclSlope = 0;
  double sclInter = 0;
  int qformCode = 0;
  int sformCode = 0;
  std::array<double, 6> quatern{};  // b c d x y z
  std::array<std::array<double, 4>, 3> srow{};
  std::size_t headerSize = kNifti1HeaderSize;
  std::string magic;
};

std::int32_t swapped32(std::int32_t v) {
  return static_cast<std::int32_t>(__builtin_bswap32(static_cast<std::uint32_t>(v)));
}

std::int32_t rawInt32(const unsigned char* bytes) {
  std::int32_t v = 0;
  std::memcpy(&v, bytes, sizeof v);
  return v;
}

// Header size and byte order from sizeof_hdr; 0 when neither 348 nor 540.
std::size_t detectHeader(const unsigned char* bytes, std::size_t size, bool& swap) {
  if (size < 4) return 0;
  const std::int32_t v = rawInt32(bytes);
  for (const std::size_t candidate : {kNifti1HeaderSize, kNifti2HeaderSize}) {
    const auto c = static_cast<std::int32_t>(candidate);
    if (v == c) {
      swap = false;
      return candidate;
    }
    if (swapped32(v) == c) {
      swap = true;
      return candidate;
    }
  }
  return 0;
}

NiftiHeader parseHeader(const unsigned char* bytes, std::size_t size, const std::string& file) {
  NiftiHeader h;
  const std::size_t headerSize = detectHeader(bytes, size, h.swap);
  if (headerSize == 0) {
    throw LoadError(Diagnostic::of<DiagnosticCode::Malformed>(
        file, {"reason", "sizeof_hdr is neither 348 nor 540: not a NIfTI file"}));
  }
  MemoryBudget::requireBytesPresent(headerSize, size, file, "NIfTI header");
  h.headerSize = headerSize;
  const HeaderView v(bytes, h.swap);
  if (headerSize == kNifti1HeaderSize) {
    h.version = 1;
    h.magic.assign(reinterpret_cast<const char*>(bytes + 344), 3);
    for (std::size_t i = 0; i < 8; ++i) {
      h.dim[i] = v.get<std::int16_t>(40 + 2 * i);
      h.pixdim[i] = static_cast<double>(v.get<float>(76 + 4 * i));
    }
    h.datatype = v.get<std::int16_t>(70);
    h.voxOffset = static_cast<double>(v.get<float>(108));
    h.sclSlope = static_cast<double>(v.get<float>(112));
    h.sclInter = static_cast<double>(v.get<float>(116));
    h.qformCode = v.get<std::int16_t>(252);
    h.sformCode = v.get<std::int16_t>(254);
    for (std::size_t i = 0; i < 6; ++i)
      h.quatern[i] = static_cast<double>(v.get<float>(256 + 4 * i));
    for (std::size_t r = 0; r < 3; ++r) {
      for (std::size_t c = 0; c < 4; ++c) {
        h.srow[r][c] = static_cast<double>(v.get<float>(280 + 16 * r + 4 * c));
      }
    }
  } else {
    h.version = 2;
    h.magic.assign(reinterpret_cast<const char*>(bytes + 4), 3);
    h.datatype = v.get<std::int16_t>(12);
    for (std::size_t i = 0; i < 8; ++i) {
      h.dim[i] = v.get<std::int64_t>(16 + 8 * i);
      h.pixdim[i] = v.get<double>(104 + 8 * i);
    }
    h.voxOffset = static_cast<double>(v.get<std::int64_t>(168));
    h.sclSlope = v.get<double>(176);
    h.sclInter = v.get<double>(184);
    h.qformCode = v.get<std::int32_t>(344);
    h.sformCode = v.get<std::int32_t>(348);
    for (std::size_t i = 0; i < 6; ++i) h.quatern[i] = v.get<double>(352 + 8 * i);
    for (std::size_t r = 0; r < 3; ++r) {
      for (std::size_t c = 0; c < 4; ++c) h.srow[r][c] = v.get<double>(400 + 32 * r + 8 * c);
    }
  }
  return h;
}

ScalarType scalarTypeOf(int datatype, const std::string& file) {
  switch (datatype) {
    case 2: return ScalarType::UInt8;
    case 4: return ScalarType::Int16;
    case 8: return ScalarType::Int32;
    case 16: return ScalarType::Float32;
    case 64: return ScalarType::Float64;
    case 256: return ScalarType::Int8;
    case 512: return ScalarType::UInt16;
    case 768: return ScalarType::UInt32;
    case 1024: return ScalarType::Int64;
    case 1280: return ScalarType::UInt64;
    default: break;
  }
  throw LoadError(Diagnostic::of<DiagnosticCode::UnsupportedPixelData>(
      file, {"reason", "NIfTI datatype " + std::to_string(datatype) +
                           " (complex, RGB or unknown) is not supported"}));
}

glm::dmat4 rasToLps(glm::dmat4 m) {
  for (int c = 0; c < 4; ++c) {
    m[c][0] = -m[c][0];
    m[c][1] = -m[c][1];
  }
  return m;
}

// Index -> RAS from the quaternion (NIfTI-1 method 2).
glm::dmat4 qformMatrix(const NiftiHeader& h) {
  double b = h.quatern[0];
  double c = h.quatern[1];
  double d = h.quatern[2];
  double a = 1.0 - (b * b + c * c + d * d);
  if (a < 1e-7) {
    const double norm = std::sqrt(b * b + c * c + d * d);
    if (norm > 0) {
      b /= norm;
      c /= norm;
      d /= norm;
    }
    a = 0.0;
  } else {
    a = std::sqrt(a);
  }
  const double qfac = h.pixdim[0] < 0 ? -1.0 : 1.0;
  const auto positive = [](double x) { return x > 0 && std::isfinite(x) ? x : 1.0; };
  const double dx = positive(h.pixdim[1]);
  const double dy = positive(h.pixdim[2]);
  const double dz = positive(h.pixdim[3]) * qfac;
  // Rotation R (row r, column c) of NIfTI-1 section "METHOD 2".
  const double r00 = a * a + b * b - c * c - d * d;
  const double r01 = 2 * (b * c - a * d);
  const double r02 = 2 * (b * d + a * c);
  const double r10 = 2 * (b * c + a * d);
  const double r11 = a * a + c * c - b * b - d * d;
  const double r12 = 2 * (c * d - a * b);
  const double r20 = 2 * (b * d - a * c);
  const double r21 = 2 * (c * d + a * b);
  const double r22 = a * a + d * d - c * c - b * b;
  glm::dmat4 m(1.0);
  m[0] = glm::dvec4(r00 * dx, r10 * dx, r20 * dx, 0);
  m[1] = glm::dvec4(r01 * dy, r11 * dy, r21 * dy, 0);
  m[2] = glm::dvec4(r02 * dz, r12 * dz, r22 * dz, 0);
  m[3] = glm::dvec4(h.quatern[3], h.quatern[4], h.quatern[5], 1);
  return m;
}

glm::dmat4 sformMatrix(const NiftiHeader& h) {
  glm::dmat4 m(1.0);
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 3; ++r) {
      m[c][r] = h.srow[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
    }
  }
  return m;
}

bool finite(const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (!std::isfinite(m[c][r])) return false;
    }
  }
  return true;
}

glm::dmat4 geometry(const NiftiHeader& h, const std::string& file, Diagnostics& diagnostics) {
  if (h.sformCode > 0) {
    const glm::dmat4 m = sformMatrix(h);
    if (finite(m) && std::abs(glm::determinant(glm::dmat3(m))) > 0) return rasToLps(m);
    diagnostics.warn(Diagnostic::of<DiagnosticCode::GeometryMismatch>(
        file, {"reason", "sform is singular or not finite; trying qform"}));
  }
  if (h.qformCode > 0) {
    const glm::dmat4 m = qformMatrix(h);
    if (finite(m)) return rasToLps(m);
    diagnostics.warn(Diagnostic::of<DiagnosticCode::GeometryMismatch>(
        file, {"reason", "qform is not finite; using pixdim only"}));
  } else {
    diagnostics.warn(Diagnostic::of<DiagnosticCode::GeometryMismatch>(
        file, {"reason", "no sform or qform; orientation unknown, pixdim spacing used"}));
  }
  glm::dmat4 m(1.0);
  for (int i = 0; i < 3; ++i) {
    const double p = h.pixdim[static_cast<std::size_t>(i) + 1];
    m[i][i] = p > 0 && std::isfinite(p) ? p : 1.0;
  }
  return rasToLps(m);
}

}  // namespace

bool NiftiReader::looksLikeNifti(const unsigned char* bytes, std::size_t size) {
  bool swap = false;
  const std::size_t headerSize = detectHeader(bytes, size, swap);
  if (headerSize == kNifti1HeaderSize && size >= kNifti1HeaderSize) {
    return (bytes[344] == 'n' && (bytes[345] == '+' || bytes[345] == 'i') && bytes[346] == '1');
  }
  if (headerSize == kNifti2HeaderSize && size >= 8) {
    return bytes[4] == 'n' && (bytes[5] == '+' || bytes[5] == 'i') && bytes[6] == '2';
  }
  return false;
}

Volume NiftiReader::read(const std::string& path, Diagnostics& diagnostics,
                         const LoadOptions& options) {
  options.report(0.0, path);
  const std::uint64_t fileSize = FileBytes::size(path);
  const std::vector<unsigned char> prefix = FileBytes::readPrefix(path, 4);
  const bool gzip = GzipInflater::isGzip(prefix.data(), prefix.size());

  std::vector<unsigned char> compressed;
  std::unique_ptr<GzipInflater> inflater;
  std::vector<unsigned char> headerBytes;
  if (gzip) {
    compressed = FileBytes::readAll(path, "compressed NIfTI");
    inflater = std::make_unique<GzipInflater>(compressed.data(), compressed.size(), path);
    headerBytes.resize(kNifti1HeaderSize);
    headerBytes.resize(inflater->read(headerBytes.data(), headerBytes.size()));
    bool swap = false;
    if (detectHeader(headerBytes.data(), headerBytes.size(), swap) == kNifti2HeaderSize) {
      headerBytes.resize(kNifti2HeaderSize);
      inflater->readExactly(headerBytes.data() + kNifti1HeaderSize,
                            kNifti2HeaderSize - kNifti1HeaderSize, "NIfTI-2 header");
    }
  } else {
    headerBytes = FileBytes::readPrefix(path, kNifti2HeaderSize);
  }
  const NiftiHeader h = parseHeader(headerBytes.data(), headerBytes.size(), path);
  if (h.magic != "n+1" && h.magic != "n+2") {
    const bool pair = h.magic == "ni1" || h.magic == "ni2";
    throw LoadError(Diagnostic::of<DiagnosticCode::Malformed>(
        path, {"reason", pair ? "two-file NIfTI (.hdr/.img) is not supported"
                              : "no NIfTI magic (plain Analyze 7.5 is not supported)"}));
  }

  // Dimensions: dim[0] axes, dims beyond 3 are extra volumes/components.
  const std::int64_t rank = h.dim[0];
  if (rank < 1 || rank > 7) {
    throw LoadError(Diagnostic::of<DiagnosticCode::Malformed>(
        path, {"reason", "dim[0] = " + std::to_string(rank) + " is not in 1..7"}));
  }
  std::array<std::int64_t, 7> size{1, 1, 1, 1, 1, 1, 1};
  for (std::size_t i = 1; i <= static_cast<std::size_t>(rank); ++i) {
    if (h.dim[i] <= 0) {
      throw LoadError(Diagnostic::of<DiagnosticCode::Malformed>(
          path, {"reason", "dim[" + std::to_string(i) + "] = " + std::to_string(h.dim[i])}));
    }
    size[i - 1] = h.dim[i];
  }
  constexpr std::int64_t maxAxis = std::numeric_limits<int>::max();
  for (std::size_t i = 0; i < 3; ++i) {
    if (size[i] > maxAxis) {
      throw LoadError(Diagnostic::of<DiagnosticCode::SizeOverBudget>(
          path, {"what", "an axis"}, {"size", std::to_string(size[i]) + " voxels"},
          {"limit", std::to_string(maxAxis) + " voxels"}));
    }
  }
  std::uint64_t extraVolumes = 1;
  for (std::size_t i = 3; i < 7; ++i) {
    extraVolumes *= static_cast<std::uint64_t>(std::min<std::int64_t>(size[i], 1 << 20));
  }
  if (extraVolumes > 1) {
    diagnostics.warn(Diagnostic::of<DiagnosticCode::UnsupportedPixelData>(
        path, {"reason", "image has more than 3 dimensions; only the first volume is read"}));
  }

  const ScalarType type = scalarTypeOf(h.datatype, path);
  const glm::ivec3 dims(static_cast<int>(size[0]), static_cast<int>(size[1]),
                        static_cast<int>(size[2]));
  const std::uint64_t dataBytes = MemoryBudget::checkedProduct(
      {static_cast<std::uint64_t>(size[0]), static_cast<std::uint64_t>(size[1]),
       static_cast<std::uint64_t>(size[2]), scalarTypeSize(type)},
      path, "voxel data");
  (void)MemoryBudget::checkedProduct(
      {static_cast<std::uint64_t>(size[0]), static_cast<std::uint64_t>(size[1]),
       static_cast<std::uint64_t>(size[2]), sizeof(std::int16_t)},
      path, "int16 volume");

  if (!std::isfinite(h.voxOffset) || h.voxOffset < static_cast<double>(h.headerSize) ||
      h.voxOffset > 1e15) {
    throw LoadError(Diagnostic::of<DiagnosticCode::Malformed>(
        path, {"reason", "vox_offset " + std::to_string(h.voxOffset) + " is invalid"}));
  }
  const auto voxOffset = static_cast<std::uint64_t>(h.voxOffset);

  std::vector<unsigned char> data;
  if (gzip) {
    GzipInflater::requirePlausible(voxOffset + dataBytes, compressed.size(), path, "voxel data");
    inflater->skip(voxOffset - headerBytes.size(), "NIfTI extensions");
    data = inflater->readVector(dataBytes, "voxel data");
  } else {
    const std::uint64_t available = fileSize > voxOffset ? fileSize - voxOffset : 0;
    MemoryBudget::requireBytesPresent(dataBytes, available, path, "voxel data");
    data = FileBytes::read(path, voxOffset, dataBytes, "voxel data");
  }
  options.report(0.7, path);

  VoxelScaling scaling;
  if (std::isfinite(h.sclSlope) && h.sclSlope != 0.0) {
    scaling.slope = h.sclSlope;
    scaling.intercept = std::isfinite(h.sclInter) ? h.sclInter : 0.0;
  }
  const bool swapData = h.swap;
  const auto nx = static_cast<std::uint64_t>(dims.x);
  const auto ny = static_cast<std::uint64_t>(dims.y);
  std::uint64_t clamped = 0;
  std::vector<std::int16_t> voxels = VoxelConverter::toInt16(
      data.data(), data.size(), type, swapData, dims, {1, nx, nx * ny}, scaling, path, clamped);
  VoxelConverter::reportClamped(clamped, path, diagnostics);

  Volume volume(dims, geometry(h, path, diagnostics), std::move(voxels));
  volume.info.sourceFormat = "NIfTI";
  volume.info.valueUnit = "";  // NIfTI does not say whether values are HU
  volume.info.fileCount = 1;
  options.report(1.0, path);
  return volume;
}

}  // namespace diaphane
