#pragma once
// The largest allocation a reader may make for data declared by a file. Every size read from a
// file is checked here, in 64 bits and against the bytes actually present, before allocating.
#include <cstdint>
#include <string>

namespace diaphane {

class MemoryBudget {
 public:
  // Default: half the physical memory, at most 16 GiB.
  static std::uint64_t limitBytes();
  static void setLimitBytes(std::uint64_t bytes);

  // Multiplies sizes with overflow detection; throws LoadError(SizeOverBudget) naming `file`
  // and `what` when the product overflows or exceeds the budget.
  static std::uint64_t checkedProduct(std::initializer_list<std::uint64_t> factors,
                                      const std::string& file, const std::string& what);
  static void require(std::uint64_t bytes, const std::string& file, const std::string& what);
  // Throws LoadError(Truncated) when `available` is smaller than `needed`.
  static void requireBytesPresent(std::uint64_t needed, std::uint64_t available,
                                  const std::string& file, const std::string& what);
};

}  // namespace diaphane
