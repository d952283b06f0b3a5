#pragma once
// What every pass of one frame reads: the visual state, the target size and the camera in the
// single precision the shaders take. `depthPrePass`: opaque segments fill a depth buffer before
// the list pass (every mode but depth complexity, which counts every fragment).
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "model/VisualState.h"

namespace diaphane::render {

class ShaderProgram;

struct RenderFrame {
  const VisualState& state;
  glm::ivec2 size;
  glm::mat4 viewProjection;
  glm::mat4 inverseViewProjection;
  bool depthPrePass;
  // The mesh level each segment is drawn at this frame (0: the full mesh), by segment index.
  std::vector<std::uint8_t> levels;

  [[nodiscard]] std::size_t levelOf(std::size_t segment) const {
    return segment < levels.size() ? levels[segment] : 0;
  }

  // The camera, viewport and ROI uniforms that the mesh passes and the resolve share
  // (snippets/ray.glsl and roi.glsl).
  void applyTo(ShaderProgram& program) const;
};

}  // namespace diaphane::render
