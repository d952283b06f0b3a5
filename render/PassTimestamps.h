#pragma once
// GL timestamp queries around the passes of a frame, read back once the frame is done.
// Timestamps rather than GL_TIME_ELAPSED: llvmpipe's elapsed-time query is wrong around the
// first work of a context.
#include <QOpenGLFunctions_4_5_Core>
#include <array>

#include "render/GlObject.h"

namespace diaphane::render {

class PassTimestamps {
 public:
  enum Point { kDepthPassStart, kListPassStart, kListPassEnd, kResolveStart, kResolveEnd, kPoints };

  explicit PassTimestamps(QOpenGLFunctions_4_5_Core& gl);

  void mark(Point point);
  // Milliseconds between two marks of this frame; 0 when the clock did not move forward.
  [[nodiscard]] double elapsedMs(Point from, Point to);

 private:
  QOpenGLFunctions_4_5_Core& gl_;
  std::array<GlQuery, kPoints> queries_;
};

}  // namespace diaphane::render
