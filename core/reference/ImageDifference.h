#pragma once
// How far two RGBA8 images of the same size are apart, in 8-bit units (LSB) over the colour
// channels: the error measures of docs/design.md (max abs, RMSE, PSNR, 99.9th percentile, share of
// channel values more than 1 LSB off, share of pixels with every channel within 1 LSB).
#include <cstdint>
#include <span>
#include <string>

namespace diaphane::reference {

struct ImageDifference {
  int maxAbs = 0;
  double rmse = 0.0;
  double psnr = 0.0;           // dB; infinite for identical images
  int percentile999 = 0;       // of the per-channel absolute errors
  double fractionOver1 = 0.0;  // channel values with |error| > 1
  double fractionPixelsWithin1 = 1.0;
  std::size_t pixels = 0;

  // Both are RGBA8, alpha ignored; throws std::invalid_argument when the sizes differ.
  [[nodiscard]] static ImageDifference between(std::span<const std::uint8_t> a,
                                               std::span<const std::uint8_t> b);
  [[nodiscard]] std::string summary() const;
};

}  // namespace diaphane::reference
