#include "render/PassTimestamps.h"

namespace diaphane::render {

PassTimestamps::PassTimestamps(QOpenGLFunctions_4_5_Core& gl) : gl_(gl) {
  for (GlQuery& query : queries_) query = GlQuery::create(gl_, GL_TIMESTAMP);
}

void PassTimestamps::mark(Point point) { gl_.glQueryCounter(queries_[point].id(), GL_TIMESTAMP); }

double PassTimestamps::elapsedMs(Point from, Point to) {
  GLuint64 start = 0;
  GLuint64 end = 0;
  gl_.glGetQueryObjectui64v(queries_[from].id(), GL_QUERY_RESULT, &start);
  gl_.glGetQueryObjectui64v(queries_[to].id(), GL_QUERY_RESULT, &end);
  return end > start ? static_cast<double>(end - start) * 1e-6 : 0.0;
}

}  // namespace diaphane::render
