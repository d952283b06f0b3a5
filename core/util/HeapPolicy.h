#pragma once
// How the C library's allocator gives memory back to the system. Each frame, the software GL
// driver (Mesa's llvmpipe) bins its triangles into tens of megabytes of 64 KiB blocks and frees
// them when the frame is rasterised. glibc's default returns the freed top of the heap to the
// system at once, so the next frame faults every one of those pages in again: on the demo at
// 640 x 360 that was 15 000 page faults and about 100 ms of a 220 ms frame
// (docs/benchmarks.md, "Freed memory kept for the next frame").
#include <cstddef>

namespace diaphane {

class HeapPolicy {
 public:
  // Freed memory up to this much stays with the process at the top of the heap.
  static constexpr std::size_t kKeptFreeBytes = std::size_t{256} << 20U;
  // Blocks of at least this size are still mapped on their own and returned when freed (volumes,
  // node buffers): glibc's own ceiling for its adaptive threshold, fixed here because setting the
  // trim threshold turns the adaptation off.
  static constexpr std::size_t kMappedFromBytes = std::size_t{32} << 20U;

  // Applies the policy to the process, first thing in main, unless the environment sets
  // DIAPHANE_SYSTEM_HEAP=1 (the benchmarks' before and after). True when the allocator took it
  // (false on a C library without these settings, or when left out).
  static bool applyToProcess();
};

}  // namespace diaphane
