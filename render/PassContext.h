#pragma once
// What a pass of one frame draws with: the frame, the case on the GPU, the frame's images and
// the clock of its pieces.
namespace diaphane::render {

class FrameTargets;
class GpuScene;
class PassTimestamps;
struct RenderFrame;

struct PassContext {
  const RenderFrame& frame;
  const GpuScene& scene;
  const FrameTargets& targets;
  PassTimestamps& timestamps;
};

}  // namespace diaphane::render
