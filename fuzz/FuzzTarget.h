#pragma once
// What every libFuzzer target of fuzz/targets shares. The readers of core/io take paths, so each
// input is written to a private temporary file with the extension the reader dispatches on; a
// LoadError is the documented answer to hostile bytes, anything else escapes and is a finding
// (libFuzzer reports an uncaught exception as a crash).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include "io/LoadOptions.h"

namespace diaphane {

class FuzzTarget {
 public:
  // Small enough that a declared size of a few million voxels is refused, not allocated: the
  // budget check is what a hostile header has to get past, and each input stays fast.
  static constexpr std::uint64_t kMemoryBudgetBytes = 64ULL << 20;

  // Writes the input to <private folder>/input<extension> (replacing the previous one) and
  // returns that path. `extension` may be compound, like ".seg.nrrd" or ".diaphane.json".
  static std::string writeInput(const std::uint8_t* data, std::size_t size,
                                const std::string& extension);
  // A second file beside the input, for targets that write what they read back.
  static std::string siblingPath(const std::string& name);
  // One thread, no progress callback: a finding must reproduce from the input alone.
  static LoadOptions loadOptions();
  // Runs `read`; returns normally for success or a LoadError, lets anything else escape.
  static void acceptLoadError(const std::function<void()>& read);
};

}  // namespace diaphane
