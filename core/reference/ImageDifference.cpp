#include "reference/ImageDifference.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace diaphane::reference {

ImageDifference ImageDifference::between(std::span<const std::uint8_t> a,
                                         std::span<const std::uint8_t> b) {
  if (a.size() != b.size() || a.size() % 4 != 0) {
    throw std::invalid_argument("images of different sizes cannot be compared");
  }
  ImageDifference result;
  result.pixels = a.size() / 4;
  std::array<std::uint64_t, 256> histogram{};
  double squares = 0.0;
  std::size_t pixelsWithin1 = 0;
  for (std::size_t pixel = 0; pixel < result.pixels; ++pixel) {
    bool within1 = true;
    for (std::size_t channel = 0; channel < 3; ++channel) {
      const int error = std::abs(int{a[4 * pixel + channel]} - int{b[4 * pixel + channel]});
      ++histogram[static_cast<std::size_t>(error)];
      squares += static_cast<double>(error * error);
      if (error > result.maxAbs) result.maxAbs = error;
      if (error > 1) within1 = false;
    }
    if (within1) ++pixelsWithin1;
  }
  if (result.pixels == 0) return result;
  const double values = static_cast<double>(result.pixels * 3);
  result.rmse = std::sqrt(squares / values);
  result.psnr = result.rmse > 0.0 ? 20.0 * std::log10(255.0 / result.rmse)
                                  : std::numeric_limits<double>::infinity();
  double below = 0.0;
  bool percentileFound = false;
  for (std::size_t error = 0; error < histogram.size(); ++error) {
    below += static_cast<double>(histogram[error]);
    if (error > 1) result.fractionOver1 += static_cast<double>(histogram[error]) / values;
    if (!percentileFound && below >= 0.999 * values) {
      result.percentile999 = static_cast<int>(error);
      percentileFound = true;
    }
  }
  result.fractionPixelsWithin1 =
      static_cast<double>(pixelsWithin1) / static_cast<double>(result.pixels);
  return result;
}

std::string ImageDifference::summary() const {
  char text[256];
  std::snprintf(text, sizeof text,
                "max %d LSB, RMSE %.3f LSB, PSNR %.1f dB, p99.9 %d LSB, %.3f %% values > 1 LSB, "
                "%.3f %% pixels within 1 LSB",
                maxAbs, rmse, psnr, percentile999, 100.0 * fractionOver1,
                100.0 * fractionPixelsWithin1);
  return text;
}

}  // namespace diaphane::reference
