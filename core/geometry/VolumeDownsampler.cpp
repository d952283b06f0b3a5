#include "geometry/VolumeDownsampler.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace diaphane {
namespace {

// One output voxel's share of the input voxels along one axis: the input voxels it overlaps,
// with the fraction of the output voxel each one covers (they sum to 1).
struct Footprint {
  int first = 0;
  std::vector<double> weights;
};

std::vector<Footprint> footprints(int from, int to) {
  const double width = static_cast<double>(from) / to;  // input voxels per output voxel
  std::vector<Footprint> result(static_cast<std::size_t>(to));
  for (int out = 0; out < to; ++out) {
    const double begin = out * width;
    const double end = (out + 1) * width;
    Footprint& footprint = result[static_cast<std::size_t>(out)];
    footprint.first = static_cast<int>(std::floor(begin));
    for (int in = footprint.first; in < from && in < end; ++in) {
      const double overlap = std::min<double>(end, in + 1) - std::max<double>(begin, in);
      if (overlap > 0.0) footprint.weights.push_back(overlap / width);
    }
  }
  return result;
}

// One input slice reduced to `to` columns and rows (x first, then y).
std::vector<double> reduceSlice(const std::int16_t* slice, glm::ivec2 from, glm::ivec2 to,
                                const std::vector<Footprint>& columns,
                                const std::vector<Footprint>& rows) {
  std::vector<double> narrowed(static_cast<std::size_t>(to.x) * static_cast<std::size_t>(from.y),
                               0.0);
  for (int y = 0; y < from.y; ++y) {
    const std::int16_t* row = slice + static_cast<std::ptrdiff_t>(y) * from.x;
    for (int x = 0; x < to.x; ++x) {
      const Footprint& footprint = columns[static_cast<std::size_t>(x)];
      double sum = 0.0;
      for (std::size_t n = 0; n < footprint.weights.size(); ++n) {
        sum += footprint.weights[n] * row[footprint.first + static_cast<int>(n)];
      }
      narrowed[static_cast<std::size_t>(y) * static_cast<std::size_t>(to.x) +
               static_cast<std::size_t>(x)] = sum;
    }
  }
  std::vector<double> reduced(static_cast<std::size_t>(to.x) * static_cast<std::size_t>(to.y), 0.0);
  for (int y = 0; y < to.y; ++y) {
    const Footprint& footprint = rows[static_cast<std::size_t>(y)];
    for (std::size_t n = 0; n < footprint.weights.size(); ++n) {
      const auto fromRow = static_cast<std::size_t>(footprint.first + static_cast<int>(n)) *
                           static_cast<std::size_t>(to.x);
      for (int x = 0; x < to.x; ++x) {
        reduced[static_cast<std::size_t>(y) * static_cast<std::size_t>(to.x) +
                static_cast<std::size_t>(x)] +=
            footprint.weights[n] * narrowed[fromRow + static_cast<std::size_t>(x)];
      }
    }
  }
  return reduced;
}

}  // namespace

glm::ivec3 VolumeDownsampler::fittingDimensions(glm::ivec3 dimensions, int maxDimension,
                                                std::uint64_t maxVoxels) {
  glm::ivec3 fitted = glm::min(dimensions, glm::ivec3(std::max(maxDimension, 1)));
  const auto voxels = [](glm::ivec3 d) {
    return static_cast<std::uint64_t>(d.x) * static_cast<std::uint64_t>(d.y) *
           static_cast<std::uint64_t>(d.z);
  };
  if (maxVoxels == 0 || voxels(fitted) <= maxVoxels) return fitted;
  // The same factor on every axis keeps the voxels' shape; rounding down may leave it a little
  // under the budget, and the loop takes off single voxels from the longest axis for the rest.
  const double factor =
      std::cbrt(static_cast<double>(maxVoxels) / static_cast<double>(voxels(fitted)));
  for (int axis = 0; axis < 3; ++axis) {
    // The margin keeps an exact factor (a cube root of 1/8 is 0.49999...) from losing a voxel.
    fitted[axis] = std::max(1, static_cast<int>(std::floor(fitted[axis] * factor + 1e-9)));
  }
  while (voxels(fitted) > maxVoxels && std::max({fitted.x, fitted.y, fitted.z}) > 1) {
    const int longest =
        fitted.x >= fitted.y && fitted.x >= fitted.z ? 0 : (fitted.y >= fitted.z ? 1 : 2);
    --fitted[longest];
  }
  return fitted;
}

glm::dmat4 VolumeDownsampler::indexToPatient(const Volume& volume, glm::ivec3 dimensions) {
  // New index i covers old indices [(i + 0.5) * f - 0.5 ± f / 2]: the box edges -0.5 and dims - 0.5
  // map onto themselves.
  const glm::dvec3 factor = glm::dvec3(volume.dimensions()) / glm::dvec3(dimensions);
  glm::dmat4 newToOld(1.0);
  for (int axis = 0; axis < 3; ++axis) {
    newToOld[axis][axis] = factor[axis];
    newToOld[3][axis] = 0.5 * factor[axis] - 0.5;
  }
  return volume.indexToPatient() * newToOld;
}

Volume VolumeDownsampler::downsample(const Volume& volume, glm::ivec3 dimensions) {
  const glm::ivec3 size = volume.dimensions();
  if (glm::any(glm::lessThan(dimensions, glm::ivec3(1))) ||
      glm::any(glm::greaterThan(dimensions, size))) {
    throw std::invalid_argument(
        "VolumeDownsampler: the new dimensions must lie between 1 and the volume's");
  }
  const std::vector<Footprint> columns = footprints(size.x, dimensions.x);
  const std::vector<Footprint> rows = footprints(size.y, dimensions.y);
  const std::vector<Footprint> slices = footprints(size.z, dimensions.z);
  const std::size_t inSlice = static_cast<std::size_t>(size.x) * static_cast<std::size_t>(size.y);
  const std::size_t outSlice =
      static_cast<std::size_t>(dimensions.x) * static_cast<std::size_t>(dimensions.y);
  std::vector<std::int16_t> voxels(outSlice * static_cast<std::size_t>(dimensions.z));
  // One output slice at a time, from the input slices it covers: the working memory is a few
  // slices, not a copy of the volume.
  for (int z = 0; z < dimensions.z; ++z) {
    const Footprint& footprint = slices[static_cast<std::size_t>(z)];
    std::vector<double> sum(outSlice, 0.0);
    for (std::size_t n = 0; n < footprint.weights.size(); ++n) {
      const std::int16_t* slice =
          volume.voxels().data() +
          inSlice * static_cast<std::size_t>(footprint.first + static_cast<int>(n));
      const std::vector<double> reduced =
          reduceSlice(slice, {size.x, size.y}, {dimensions.x, dimensions.y}, columns, rows);
      for (std::size_t i = 0; i < outSlice; ++i) sum[i] += footprint.weights[n] * reduced[i];
    }
    // A weighted mean of int16 values lies within their range: the rounding cannot overflow.
    std::transform(
        sum.begin(), sum.end(),
        voxels.begin() + static_cast<std::ptrdiff_t>(outSlice * static_cast<std::size_t>(z)),
        [](double value) { return static_cast<std::int16_t>(std::lround(value)); });
  }
  Volume result(dimensions, indexToPatient(volume, dimensions), std::move(voxels));
  result.info = volume.info;
  return result;
}

}  // namespace diaphane
