#include "render/ListCache.h"

#include "render/RenderFrame.h"

namespace diaphane::render {

ListCache::Inputs ListCache::inputsOf(const RenderFrame& frame,
                                      const std::vector<std::size_t>& drawn,
                                      const RendererSettings& settings) {
  Inputs inputs;
  inputs.viewProjection = frame.viewProjection;
  inputs.size = frame.size;
  inputs.drawn = drawn;
  for (const std::size_t segment : drawn) {
    const SegmentAppearance& look = frame.state.segments[segment];
    inputs.colors.emplace_back(look.color, look.opacity);
    inputs.levels.push_back(frame.levels[segment]);
  }
  inputs.depthPrePass = frame.depthPrePass;
  inputs.clipMeshes = frame.state.roi.enabled && frame.state.roi.clipMeshes;
  if (inputs.clipMeshes) inputs.roi = frame.state.roi;
  inputs.nodeBudgetBytes = settings.nodeBudgetBytes;
  inputs.maxChunkBytes = settings.maxChunkBytes;
  return inputs;
}

bool ListCache::restore(const Inputs& inputs, FrameStatistics& statistics) const {
  if (!kept_ || !(kept_->inputs == inputs)) return false;
  const FrameStatistics& kept = kept_->statistics;
  statistics.fragments = kept.fragments;
  statistics.fragmentsNeeded = kept.fragmentsNeeded;
  statistics.fallbackActive = kept.fallbackActive;
  statistics.omittedSegments = kept.omittedSegments;
  statistics.nodeCapacity = kept.nodeCapacity;
  statistics.nodeBytes = kept.nodeBytes;
  statistics.nodeChunks = kept.nodeChunks;
  statistics.listsReused = true;
  return true;
}

void ListCache::remember(Inputs inputs, const FrameStatistics& statistics) {
  kept_ = Kept{std::move(inputs), statistics};
}

}  // namespace diaphane::render
