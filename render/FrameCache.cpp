#include "render/FrameCache.h"

namespace diaphane::render {

bool FrameCache::matches(const VisualState& state, const glm::dmat4& view,
                         const glm::dmat4& projection, glm::ivec2 size,
                         const RendererSettings& settings) const {
  return last_ && last_->size == size && last_->view == view && last_->projection == projection &&
         last_->settings == settings && last_->state == state;
}

void FrameCache::remember(const VisualState& state, const glm::dmat4& view,
                          const glm::dmat4& projection, glm::ivec2 size,
                          const RendererSettings& settings) {
  last_ = Inputs{state, view, projection, size, settings};
}

}  // namespace diaphane::render
