#include "io/volume/VoxelConverter.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "model/Diagnostics.h"
#include "util/MemoryBudget.h"

namespace diaphane {
namespace {

template <typename T>
T loadElement(const unsigned char* p, bool swapBytes) {
  std::array<unsigned char, sizeof(T)> raw{};
  std::memcpy(raw.data(), p, sizeof(T));
  if (swapBytes) std::reverse(raw.begin(), raw.end());
  return std::bit_cast<T>(raw);
}

std::int16_t clampDouble(double value, std::uint64_t& clamped) {
  if (std::isnan(value)) {
    ++clamped;
    return 0;
  }
  const double rounded = std::round(value);
  if (rounded < -32768.0) {
    ++clamped;
    return std::numeric_limits<std::int16_t>::min();
  }
  if (rounded > 32767.0) {
    ++clamped;
    return std::numeric_limits<std::int16_t>::max();
  }
  return static_cast<std::int16_t>(rounded);
}

template <typename T>
std::int16_t convertOne(T raw, const VoxelScaling& scaling, bool identity, std::uint64_t& clamped) {
  if constexpr (std::is_integral_v<T>) {
    if (identity) {
      if constexpr (std::is_signed_v<T>) {
        if (static_cast<std::int64_t>(raw) < -32768) {
          ++clamped;
          return std::numeric_limits<std::int16_t>::min();
        }
      }
      if (static_cast<std::uint64_t>(raw) > 32767U &&
          (!std::is_signed_v<T> || static_cast<std::int64_t>(raw) > 32767)) {
        ++clamped;
        return std::numeric_limits<std::int16_t>::max();
      }
      return static_cast<std::int16_t>(raw);
    }
  }
  return clampDouble(static_cast<double>(raw) * scaling.slope + scaling.intercept, clamped);
}

template <typename T>
void gather(const unsigned char* bytes, bool swapBytes, glm::ivec3 dims,
            const std::array<std::uint64_t, 3>& strides, const VoxelScaling& scaling,
            std::vector<std::int16_t>& out, std::uint64_t& clamped) {
  const bool identity = scaling.identity();
  const bool swap = swapBytes && sizeof(T) > 1;
  std::size_t n = 0;
  for (int k = 0; k < dims.z; ++k) {
    for (int j = 0; j < dims.y; ++j) {
      const std::uint64_t row =
          static_cast<std::uint64_t>(j) * strides[1] + static_cast<std::uint64_t>(k) * strides[2];
      for (int i = 0; i < dims.x; ++i) {
        const std::uint64_t element = row + static_cast<std::uint64_t>(i) * strides[0];
        const T raw = loadElement<T>(bytes + element * sizeof(T), swap);
        out[n++] = convertOne<T>(raw, scaling, identity, clamped);
      }
    }
  }
}

}  // namespace

std::vector<std::int16_t> VoxelConverter::toInt16(const unsigned char* bytes,
                                                  std::uint64_t byteCount, ScalarType type,
                                                  bool swapBytes, glm::ivec3 dims,
                                                  std::array<std::uint64_t, 3> strides,
                                                  VoxelScaling scaling, const std::string& file,
                                                  std::uint64_t& clamped) {
  clamped = 0;
  if (dims.x <= 0 || dims.y <= 0 || dims.z <= 0) return {};
  const std::uint64_t elementSize = scalarTypeSize(type);
  const std::uint64_t lastElement = static_cast<std::uint64_t>(dims.x - 1) * strides[0] +
                                    static_cast<std::uint64_t>(dims.y - 1) * strides[1] +
                                    static_cast<std::uint64_t>(dims.z - 1) * strides[2];
  MemoryBudget::requireBytesPresent((lastElement + 1) * elementSize, byteCount, file, "voxel data");
  const std::uint64_t count = MemoryBudget::checkedProduct(
      {static_cast<std::uint64_t>(dims.x), static_cast<std::uint64_t>(dims.y),
       static_cast<std::uint64_t>(dims.z), sizeof(std::int16_t)},
      file, "int16 volume");
  std::vector<std::int16_t> out(static_cast<std::size_t>(count / sizeof(std::int16_t)));
  switch (type) {
    case ScalarType::Int8:
      gather<std::int8_t>(bytes, swapBytes, dims, strides, scaling, out, clamped);
      break;
    case ScalarType::UInt8:
      gather<std::uint8_t>(bytes, swapBytes, dims, strides, scaling, out, clamped);
      break;
    case ScalarType::Int16:
      gather<std::int16_t>(bytes, swapBytes, dims, strides, scaling, out, clamped);
      break;
    case ScalarType::UInt16:
      gather<std::uint16_t>(bytes, swapBytes, dims, strides, scaling, out, clamped);
      break;
    case ScalarType::Int32:
      gather<std::int32_t>(bytes, swapBytes, dims, strides, scaling, out, clamped);
      break;
    case ScalarType::UInt32:
      gather<std::uint32_t>(bytes, swapBytes, dims, strides, scaling, out, clamped);
      break;
    case ScalarType::Int64:
      gather<std::int64_t>(bytes, swapBytes, dims, strides, scaling, out, clamped);
      break;
    case ScalarType::UInt64:
      gather<std::uint64_t>(bytes, swapBytes, dims, strides, scaling, out, clamped);
      break;
    case ScalarType::Float32:
      gather<float>(bytes, swapBytes, dims, strides, scaling, out, clamped);
      break;
    case ScalarType::Float64:
      gather<double>(bytes, swapBytes, dims, strides, scaling, out, clamped);
      break;
  }
  return out;
}

void VoxelConverter::reportClamped(std::uint64_t clamped, const std::string& file,
                                   Diagnostics& diagnostics) {
  if (clamped > 0) {
    diagnostics.warn(
        Diagnostic::of<DiagnosticCode::ValuesClamped>(file, {"count", std::to_string(clamped)}));
  }
}

}  // namespace diaphane
