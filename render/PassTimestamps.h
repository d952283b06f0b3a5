#pragma once
// The GPU time of each pass of a frame, from GL timestamp queries around every piece of it (a
// frame rendered in pieces has idle time between them, which must not count), summed once the
// frame is done. Timestamps rather than GL_TIME_ELAPSED: llvmpipe's elapsed-time query is wrong
// around the first work of a context.
#include <QOpenGLFunctions_4_5_Core>
#include <array>
#include <vector>

#include "render/GlObject.h"

namespace diaphane::render {

class PassTimestamps {
 public:
  // The opaque-surfaces pass counts as the depth pass (FrameStatistics::opaqueSurfacesOnly).
  enum Pass { kDepthPass, kListPass, kResolvePass, kPasses };

  explicit PassTimestamps(QOpenGLFunctions_4_5_Core& gl);

  void startFrame();
  // Around one piece of `pass`; every begin has its end before the next begin.
  void begin(Pass pass);
  void end(Pass pass);
  // The summed time of the pass's pieces this frame; 0 when it had none.
  [[nodiscard]] double elapsedMs(Pass pass);

 private:
  [[nodiscard]] GLuint query(std::size_t index);

  QOpenGLFunctions_4_5_Core& gl_;
  std::vector<GlQuery> pool_;  // reused from frame to frame
  std::size_t used_ = 0;
  std::array<std::vector<std::size_t>, kPasses> pieces_;  // the begin query of each piece
};

}  // namespace diaphane::render
