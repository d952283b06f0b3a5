#pragma once
// How the GL renderer samples and what it may spend; not user state (that is VisualState).
#include <cstdint>
#include <vector>

namespace diaphane::render {

struct RendererSettings {
  double stepMm = 0.0;  // 0: half the smallest voxel spacing
  bool jitter = true;
  std::uint32_t jitterSeed = 0;
  bool earlyStop = true;  // stops only when the 8-bit result cannot change
  // Pre-integrated classification (docs/rendering.md, "Pre-integration"): each piece of the
  // ray from the HU at its two ends through tables built when the classification or the step
  // changes, instead of at its midpoint. Off by default: the midpoint rule's images stay.
  bool preintegrated = false;
  // Node storage the renderer may allocate. Past it, the deterministic fallback of
  // docs/rendering.md leaves whole segments out and says which.
  std::uint64_t nodeBudgetBytes = 512ULL << 20;
  // Bytes per SSBO binding; 0 takes GL_MAX_SHADER_STORAGE_BLOCK_SIZE. Tests set it small to
  // exercise the split over several bindings.
  std::uint64_t maxChunkBytes = 0;
  // The paper's Algorithm 2 as written, for the benchmark only (never offered in the UI).
  bool paperVariant = false;
  // The order segments are drawn in (indices into the case's segments); empty: natural order.
  // The image must not depend on it.
  std::vector<std::size_t> drawOrder;
  // A frame whose inputs (state, matrices, size, settings, case) equal the last one's is not
  // rendered again: its kept result is copied to the target. Benchmarks that time repeated
  // frames switch it off.
  bool reuseUnchangedFrames = true;
  // A classification that is transparent at every HU (opacity 0 everywhere, or a greyscale
  // opacity of 0) adds nothing: the volume is not marched. Off only to prove that in tests.
  bool skipTransparentVolume = true;
  // With the ROI clipping the meshes, a segment whose box lies outside the ROI is not drawn
  // (every fragment of it would be discarded). Off only to prove that in tests.
  bool skipMeshesOutsideRoi = true;
  // The march steps over bricks of the volume where every sample classifies as transparent, in
  // whole steps, so the image is bit-identical to sampling them. Off only to prove that.
  bool skipEmptyBricks = true;
  // The fragment lists are kept when nothing they depend on changed (camera, size, the drawn
  // segments with their colours and opacities, the ROI's mesh clipping, the mode's pre-pass and
  // the node settings): a change of window, transfer function, colour adjustment, background,
  // shading or step runs the resolve alone. Off only to prove that.
  bool reuseUnchangedLists = true;
  // With every drawn segment opaque, no list is built: the depth test keeps each pixel's nearest
  // fragment and the resolve composites that one. Off only to prove it equal to the lists.
  bool skipListsForOpaqueMeshes = true;
  // The resolve's local sort size (lists longer than it are merge-sorted in place); 0: 64. The
  // image does not depend on it; the benchmark measures the sizes against each other.
  int localSortCapacity = 0;
  // The largest volume texture on any axis; 0 takes GL_MAX_3D_TEXTURE_SIZE, and a smaller value
  // caps it (tests on llvmpipe, whose limit is 2048). A larger volume is resampled on the CPU to
  // fit, over the same patient box, and statistics and volumeResampling() say so.
  int max3dTextureSize = 0;
  // The most bytes the volume texture may take (R32F, 4 a voxel); 0: no budget beyond the GPU's
  // own. A larger volume is resampled as above.
  std::uint64_t volumeBudgetBytes = 0;
  // Tests only: an allocation (volume texture, node buffer, frame targets) of more bytes than this
  // is treated as a GL_OUT_OF_MEMORY, because llvmpipe cannot be made to report one safely
  // (docs/rendering.md, "Out of GPU memory"); 0: off.
  std::uint64_t simulatedAllocationLimitBytes = 0;

  // Draws each segment at the coarsest of its mesh levels (Segment::levels) whose error is at
  // most this many pixels at the segment's nearest distance; 0 draws the full meshes. The view's
  // interactive frames use half a pixel; full-quality frames, tests and the command line 0.
  double meshDetailPixels = 0.0;

  bool operator==(const RendererSettings&) const = default;
};

}  // namespace diaphane::render
