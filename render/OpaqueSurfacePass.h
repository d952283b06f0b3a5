#pragma once
// Pass 1 when every drawn segment is opaque (RendererSettings::skipListsForOpaqueMeshes): the
// nearest fragment per pixel is all the resolve needs, and the depth test finds it without a
// list. It is kept as (colour, t) in the frame targets' rg32ui surfaces image.
#include <QOpenGLFunctions_4_5_Core>
#include <vector>

#include "render/ShaderProgram.h"

namespace diaphane::render {

class FrameTargets;
class GpuScene;
class PassTimestamps;
struct RenderFrame;

class OpaqueSurfacePass {
 public:
  explicit OpaqueSurfacePass(QOpenGLFunctions_4_5_Core& gl);

  void draw(const RenderFrame& frame, const std::vector<std::size_t>& drawn, const GpuScene& scene,
            const FrameTargets& targets, PassTimestamps& timestamps);

 private:
  QOpenGLFunctions_4_5_Core& gl_;
  ShaderProgram program_;  // fragments.frag with OPAQUE_SURFACES
};

}  // namespace diaphane::render
