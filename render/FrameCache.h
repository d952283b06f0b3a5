#pragma once
// The inputs of the last frame rendered (RendererSettings::reuseUnchangedFrames): a frame whose
// state, camera, size and settings all equal them shows the kept result without running a pass.
#include <glm/glm.hpp>
#include <optional>

#include "model/VisualState.h"
#include "render/RendererSettings.h"

namespace diaphane::render {

class FrameCache {
 public:
  [[nodiscard]] bool matches(const VisualState& state, const glm::dmat4& view,
                             const glm::dmat4& projection, glm::ivec2 size,
                             const RendererSettings& settings) const;
  // Called once a frame has completed; its result stays in the frame targets.
  void remember(const VisualState& state, const glm::dmat4& view, const glm::dmat4& projection,
                glm::ivec2 size, const RendererSettings& settings);
  void forget() { last_.reset(); }

 private:
  struct Inputs {
    VisualState state;
    glm::dmat4 view{1.0};
    glm::dmat4 projection{1.0};
    glm::ivec2 size{0};
    RendererSettings settings;
  };
  std::optional<Inputs> last_;
};

}  // namespace diaphane::render
