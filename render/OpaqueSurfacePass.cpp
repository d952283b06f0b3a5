#include "render/OpaqueSurfacePass.h"

#include <cmath>

#include "render/FrameTargets.h"
#include "render/GpuScene.h"
#include "render/PassTimestamps.h"
#include "render/RenderFrame.h"
#include "util/Stopwatch.h"

namespace diaphane::render {

OpaqueSurfacePass::OpaqueSurfacePass(QOpenGLFunctions_4_5_Core& gl)
    : gl_(gl),
      program_(gl, "mesh.vert", "fragments.frag", std::vector<std::string>{"OPAQUE_SURFACES"}) {}

void OpaqueSurfacePass::begin(const PassContext& pass, std::vector<std::size_t> drawn) {
  drawn_ = std::move(drawn);
  cursor_.restart();
  total_ = cursor_.left(pass.scene, pass.frame, drawn_);
  done_ = 0;
  gl_.glDepthMask(GL_TRUE);                          // clears obey the mask
  const GLuint none[4] = {0U, 0x7F800000U, 0U, 0U};  // t = +inf: no surface
  gl_.glClearNamedFramebufferuiv(pass.targets.surfacesFramebuffer(), GL_COLOR, 0, none);
  const GLfloat farthest = 1.0F;
  gl_.glClearNamedFramebufferfv(pass.targets.surfacesFramebuffer(), GL_DEPTH, 0, &farthest);
}

void OpaqueSurfacePass::setUp(const PassContext& pass) {
  gl_.glBindFramebuffer(GL_FRAMEBUFFER, pass.targets.surfacesFramebuffer());
  gl_.glViewport(0, 0, pass.frame.size.x, pass.frame.size.y);
  gl_.glDisable(GL_CULL_FACE);  // two-sided, as in the list pass
  gl_.glDisable(GL_BLEND);
  gl_.glDisable(GL_POLYGON_OFFSET_FILL);
  gl_.glEnable(GL_DEPTH_TEST);
  gl_.glDepthMask(GL_TRUE);
  gl_.glDepthFunc(GL_LESS);
  gl_.glBindVertexArray(pass.scene.vertexArray());
  pass.frame.applyTo(program_);
  program_.use();
}

bool OpaqueSurfacePass::advance(const PassContext& pass, double sliceMs) {
  setUp(pass);
  const bool bounded = std::isfinite(sliceMs);
  const auto setColor = [&](std::size_t segment) {
    const SegmentAppearance& look = pass.frame.state.segments[segment];
    program_.set("uColor", glm::vec4(look.color, look.opacity));
  };
  const Stopwatch slice;
  while (!cursor_.atEnd(drawn_)) {
    const Stopwatch piece;
    const std::uint64_t wanted = triangles_.units(sliceMs - slice.elapsedMs(), total_ - done_);
    // Timed as the depth pass (FrameStatistics::opaqueSurfacesOnly); no list pass runs.
    pass.timestamps.begin(PassTimestamps::kDepthPass);
    const std::uint64_t drawn = cursor_.draw(pass.scene, pass.frame, drawn_, wanted, setColor);
    pass.timestamps.end(PassTimestamps::kDepthPass);
    done_ += drawn;
    if (bounded) {
      gl_.glFinish();
      triangles_.record(drawn, piece.elapsedMs());
    }
    if (slice.elapsedMs() >= sliceMs) break;
  }
  if (!cursor_.atEnd(drawn_)) return false;
  gl_.glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT);
  return true;
}

double OpaqueSurfacePass::progress() const {
  return total_ > 0 ? static_cast<double>(done_) / static_cast<double>(total_) : 1.0;
}

}  // namespace diaphane::render
