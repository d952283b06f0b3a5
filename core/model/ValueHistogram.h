#pragma once
// How often each value occurs in a volume, in equal bins over its value range: the background of
// the transfer function editor. Counts span many orders of magnitude (air and soft tissue dwarf
// bone), so it also gives a log-scaled height that keeps the small peaks visible.
#include <cstdint>
#include <span>
#include <vector>

namespace diaphane {

class Volume;

class ValueHistogram {
 public:
  ValueHistogram() = default;  // empty: no bins
  // `binCount` equal bins over [smallest, largest] value; the largest value falls in the last
  // bin. A single-valued input puts everything in the first bin. Throws std::invalid_argument
  // when binCount < 1.
  ValueHistogram(std::span<const std::int16_t> values, int binCount);
  ValueHistogram(const Volume& volume, int binCount);

  [[nodiscard]] bool empty() const { return counts_.empty(); }
  [[nodiscard]] int binCount() const { return static_cast<int>(counts_.size()); }
  [[nodiscard]] int minimumValue() const { return minimum_; }
  [[nodiscard]] int maximumValue() const { return maximum_; }
  [[nodiscard]] std::uint64_t count(int bin) const;
  [[nodiscard]] const std::vector<std::uint64_t>& counts() const { return counts_; }
  [[nodiscard]] std::uint64_t largestCount() const { return largest_; }
  // The bin a value belongs to, clamped to the first and last bin.
  [[nodiscard]] int binOf(int value) const;
  // Lower edge of a bin in value units; binLowerEdge(binCount()) is the upper end of the range.
  [[nodiscard]] double binLowerEdge(int bin) const;
  // log(1 + count) / log(1 + largest count): 0 for an empty bin, 1 for the fullest.
  [[nodiscard]] double logHeight(int bin) const;

 private:
  std::vector<std::uint64_t> counts_;
  int minimum_ = 0;
  int maximum_ = 0;
  std::uint64_t largest_ = 0;
};

}  // namespace diaphane
