#include "render/OpaqueSurfacePass.h"

#include <array>

#include "render/FrameTargets.h"
#include "render/GpuScene.h"
#include "render/PassTimestamps.h"
#include "render/RenderFrame.h"

namespace diaphane::render {

OpaqueSurfacePass::OpaqueSurfacePass(QOpenGLFunctions_4_5_Core& gl)
    : gl_(gl),
      program_(gl, "mesh.vert", "fragments.frag", std::vector<std::string>{"OPAQUE_SURFACES"}) {}

void OpaqueSurfacePass::draw(const RenderFrame& frame, const std::vector<std::size_t>& drawn,
                             const GpuScene& scene, const FrameTargets& targets,
                             PassTimestamps& timestamps) {
  gl_.glBindFramebuffer(GL_FRAMEBUFFER, targets.surfacesFramebuffer());
  gl_.glViewport(0, 0, frame.size.x, frame.size.y);
  gl_.glDisable(GL_CULL_FACE);  // two-sided, as in the list pass
  gl_.glDisable(GL_BLEND);
  gl_.glEnable(GL_DEPTH_TEST);
  gl_.glDepthMask(GL_TRUE);
  gl_.glDepthFunc(GL_LESS);
  const GLuint none[4] = {0U, 0x7F800000U, 0U, 0U};  // t = +inf: no surface
  gl_.glClearNamedFramebufferuiv(targets.surfacesFramebuffer(), GL_COLOR, 0, none);
  gl_.glClearNamedFramebufferfv(targets.surfacesFramebuffer(), GL_DEPTH, 0,
                                std::array<GLfloat, 1>{1.0F}.data());
  gl_.glBindVertexArray(scene.vertexArray());
  // Timed as the depth pass (FrameStatistics::opaqueSurfacesOnly); no list pass runs.
  timestamps.mark(PassTimestamps::kDepthPassStart);
  frame.applyTo(program_);
  program_.use();
  for (const std::size_t segment : drawn) {
    const SegmentAppearance& look = frame.state.segments[segment];
    program_.set("uColor", glm::vec4(look.color, look.opacity));
    scene.draw(segment);
  }
  timestamps.mark(PassTimestamps::kListPassStart);
  timestamps.mark(PassTimestamps::kListPassEnd);
  gl_.glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT);
  gl_.glDisable(GL_DEPTH_TEST);
}

}  // namespace diaphane::render
