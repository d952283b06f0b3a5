#include "model/ValueHistogram.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "model/Volume.h"

namespace diaphane {

ValueHistogram::ValueHistogram(std::span<const std::int16_t> values, int binCount) {
  if (binCount < 1) throw std::invalid_argument("ValueHistogram: bin count must be at least 1");
  counts_.assign(static_cast<std::size_t>(binCount), 0);
  if (values.empty()) return;
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  minimum_ = *lo;
  maximum_ = *hi;
  for (const std::int16_t value : values) ++counts_[static_cast<std::size_t>(binOf(value))];
  largest_ = *std::max_element(counts_.begin(), counts_.end());
}

ValueHistogram::ValueHistogram(const Volume& volume, int binCount)
    : ValueHistogram(volume.voxels(), binCount) {}

std::uint64_t ValueHistogram::count(int bin) const {
  return counts_.at(static_cast<std::size_t>(bin));
}

int ValueHistogram::binOf(int value) const {
  if (counts_.empty()) return 0;
  // Integer arithmetic keeps the bin of each value exact; the span is at least 1 so a
  // single-valued volume lands in bin 0, and the maximum (offset == span) is folded into the
  // last bin.
  const std::int64_t span = std::max<std::int64_t>(1, std::int64_t{maximum_} - minimum_);
  const std::int64_t offset = std::clamp<std::int64_t>(std::int64_t{value} - minimum_, 0, span);
  const std::int64_t bin = offset * binCount() / span;
  return static_cast<int>(std::min<std::int64_t>(bin, binCount() - 1));
}

double ValueHistogram::binLowerEdge(int bin) const {
  if (counts_.empty()) return minimum_;
  const double span = std::max(1, maximum_ - minimum_);
  return minimum_ + span * bin / binCount();
}

double ValueHistogram::logHeight(int bin) const {
  if (largest_ == 0) return 0.0;
  return std::log1p(static_cast<double>(count(bin))) / std::log1p(static_cast<double>(largest_));
}

}  // namespace diaphane
