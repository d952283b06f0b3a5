#pragma once
// A method that GlFrameTimer renders in its rounds beside our configurations, one frame per
// round, so that its times share the machine's noise with ours: a peer (VTK) that draws in a GL
// context of its own. The interface keeps the peer's library (VTK) out of the timer.
#include "model/Camera.h"

namespace diaphane::bench {

class InterleavedPeer {
 public:
  InterleavedPeer() = default;
  virtual ~InterleavedPeer() = default;
  InterleavedPeer(const InterleavedPeer&) = delete;
  InterleavedPeer& operator=(const InterleavedPeer&) = delete;

  // Renders one frame seen by `camera` and returns its wall ms. The peer makes its own context
  // current (the timer's may be), and the span must include a glFinish of that context before
  // and after the frame, as ours does.
  [[nodiscard]] virtual double timedFrame(const Camera& camera) = 0;
};

}  // namespace diaphane::bench
