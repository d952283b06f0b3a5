#pragma once
// What one frame cost and held. Times come from GL timestamp queries around each pass.
#include <cstdint>
#include <optional>
#include <vector>

#include "render/GpuAllocationFailure.h"

namespace diaphane::render {

struct FrameStatistics {
  std::uint64_t fragments = 0;      // nodes stored in the final attempt
  std::uint32_t maxListLength = 0;  // also the top of the depth-complexity legend
  double meanListLength = 0.0;      // over pixels with at least one fragment
  std::uint64_t nodeCapacity = 0;
  std::uint64_t nodeBytes = 0;
  int nodeChunks = 0;              // SSBO bindings in use
  std::uint64_t textureBytes = 0;  // volume, classification table, heads, counts, depth
  std::uint64_t meshBytes = 0;
  double depthPassMs = 0.0;
  double listPassMs = 0.0;
  double resolvePassMs = 0.0;
  double totalGpuMs = 0.0;
  // Wall time spent in the frame's pieces on the calling thread: in the mesh pass (0 when none
  // ran) and in the resolve. Rendered in slices, each piece is waited for, so these are what the
  // frame cost the view; rendered whole on a GPU, they only count the calls.
  double meshWallMs = 0.0;
  double resolveWallMs = 0.0;
  int attempts = 0;             // list passes run; > 1 when the buffer grew
  bool fallbackActive = false;  // the node budget was too small: segments left out
  // Pixels with more than 4096 fragments, which llvmpipe's loop limit may cut short.
  std::uint32_t pixelsPastLayerLimit = 0;
  std::vector<std::size_t> omittedSegments;
  std::uint64_t fragmentsNeeded = 0;  // the counter of the first attempt
  unsigned glErrors = 0;
  // The inputs equalled the previous frame's: its result was copied, no pass ran (the counts
  // above are that frame's, the pass times 0).
  bool reusedPreviousFrame = false;
  bool volumeMarched = false;  // the resolve sampled the volume this frame
  // The share of the volume's bricks that the march samples (the rest classify as transparent
  // and are stepped over); 1 when empty-space skipping is off or not possible.
  double sampledBrickFraction = 1.0;
  std::size_t segmentsDrawn = 0;  // rasterised into the lists this frame
  // The triangles of the drawn segments at the levels drawn (RendererSettings::meshDetailPixels),
  // and how many of the segments were drawn at a coarser level than their full mesh.
  std::uint64_t trianglesDrawn = 0;
  std::size_t segmentsCoarser = 0;
  // The previous frame's fragment lists (or its nearest opaque surfaces) were resolved again:
  // the list figures above are theirs, the depth and list pass times 0.
  bool listsReused = false;
  int localSortCapacity = 0;  // the resolve variant used (RendererSettings::localSortCapacity)
  // Every drawn segment was opaque: no list, the nearest fragment per pixel by the depth test
  // (fragments and list figures 0; the depth pass time is that pass).
  bool opaqueSurfacesOnly = false;
  // The volume drawn is a resampled copy (HybridRenderer::volumeResampling says of what size).
  bool volumeResampled = false;
  // The latest allocation the GPU refused since the case was set, while the renderer works
  // around it (no volume, a smaller node budget, or no frame at this size).
  std::optional<GpuAllocationFailure> gpuMemoryFailure;
  // The frame targets could not be allocated at this size: the target was only cleared.
  bool frameSkipped = false;
};

}  // namespace diaphane::render
