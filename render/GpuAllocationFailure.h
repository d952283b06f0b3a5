#pragma once
// An allocation the GPU refused (GL_OUT_OF_MEMORY): which resource and how large it was. The
// renderer keeps going without it (see docs/rendering.md, "Out of GPU memory"); the ui says so.
#include <cstdint>

namespace diaphane::render {

enum class GpuResource { VolumeTexture, NodeBuffer, FrameTargets };

struct GpuAllocationFailure {
  GpuResource resource = GpuResource::VolumeTexture;
  std::uint64_t bytes = 0;
  bool operator==(const GpuAllocationFailure&) const = default;
};

// "volume texture", "node buffer", "frame targets": for logs and machine-readable output.
[[nodiscard]] constexpr const char* gpuResourceName(GpuResource resource) {
  switch (resource) {
    case GpuResource::VolumeTexture: return "volume texture";
    case GpuResource::NodeBuffer: return "node buffer";
    case GpuResource::FrameTargets: return "frame targets";
  }
  return "unknown";
}

}  // namespace diaphane::render
