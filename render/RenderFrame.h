#pragma once
// What every pass of one frame reads: the visual state, the target size and the camera in the
// single precision the shaders take. `depthPrePass`: opaque segments fill a depth buffer before
// the list pass (every mode but depth complexity, which counts every fragment).
#include <glm/glm.hpp>

#include "model/VisualState.h"

namespace diaphane::render {

class ShaderProgram;

struct RenderFrame {
  const VisualState& state;
  glm::ivec2 size;
  glm::mat4 viewProjection;
  glm::mat4 inverseViewProjection;
  bool depthPrePass;

  // The camera, viewport and ROI uniforms that the mesh passes and the resolve share
  // (snippets/ray.glsl and roi.glsl).
  void applyTo(ShaderProgram& program) const;
};

}  // namespace diaphane::render
