#include "render/PassTimestamps.h"

namespace diaphane::render {

PassTimestamps::PassTimestamps(QOpenGLFunctions_4_5_Core& gl) : gl_(gl) {}

void PassTimestamps::startFrame() {
  used_ = 0;
  for (auto& pieces : pieces_) pieces.clear();
}

GLuint PassTimestamps::query(std::size_t index) {
  while (pool_.size() <= index) pool_.push_back(GlQuery::create(gl_, GL_TIMESTAMP));
  return pool_[index].id();
}

void PassTimestamps::begin(Pass pass) {
  pieces_[pass].push_back(used_);
  gl_.glQueryCounter(query(used_++), GL_TIMESTAMP);
  // llvmpipe takes a timestamp when its queued drawing is flushed, but runs a compute dispatch
  // at once: without the flush, a resolve with no drawing before it (MIP, kept lists) would be
  // timed from after its own dispatch.
  gl_.glFlush();
}

void PassTimestamps::end(Pass /*pass*/) { gl_.glQueryCounter(query(used_++), GL_TIMESTAMP); }

double PassTimestamps::elapsedMs(Pass pass) {
  double total = 0.0;
  for (const std::size_t first : pieces_[pass]) {
    GLuint64 start = 0;
    GLuint64 end = 0;
    gl_.glGetQueryObjectui64v(pool_[first].id(), GL_QUERY_RESULT, &start);
    gl_.glGetQueryObjectui64v(pool_[first + 1].id(), GL_QUERY_RESULT, &end);
    if (end > start) total += static_cast<double>(end - start) * 1e-6;
  }
  return total;
}

}  // namespace diaphane::render
