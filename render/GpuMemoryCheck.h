#pragma once
// Tells whether a GL allocation succeeded: called right after the glTextureStorage* or
// glNamedBufferData, it reads the pending GL errors, and GL_OUT_OF_MEMORY means the storage was
// not made. Other errors it reads are counted (the frame statistics report them) rather than
// lost. A test seam can refuse allocations above a size as if the GPU had, because llvmpipe
// commits texture memory at once and only refuses sizes far beyond the host's (docs/rendering.md).
#include <QOpenGLFunctions_4_5_Core>
#include <cstdint>
#include <optional>

#include "render/GpuAllocationFailure.h"

namespace diaphane::render {

class GpuMemoryCheck {
 public:
  explicit GpuMemoryCheck(QOpenGLFunctions_4_5_Core& gl) : gl_(gl) {}

  // 0: only the GPU refuses; otherwise an allocation of more bytes counts as refused too.
  void setSimulatedLimit(std::uint64_t bytes) { simulatedLimit_ = bytes; }
  // True when the allocation of `bytes` for `resource` just made succeeded; otherwise it is
  // recorded as the latest failure.
  [[nodiscard]] bool succeeded(GpuResource resource, std::uint64_t bytes);
  // Drains the error queue without an allocation to blame: errors before the caller's work.
  void discardPendingErrors();

  [[nodiscard]] const std::optional<GpuAllocationFailure>& latestFailure() const {
    return latestFailure_;
  }
  void forgetFailure() { latestFailure_.reset(); }
  // The errors other than GL_OUT_OF_MEMORY read since the last call.
  [[nodiscard]] unsigned takeOtherErrors();

 private:
  QOpenGLFunctions_4_5_Core& gl_;
  std::uint64_t simulatedLimit_ = 0;
  std::optional<GpuAllocationFailure> latestFailure_;
  unsigned otherErrors_ = 0;
};

}  // namespace diaphane::render
