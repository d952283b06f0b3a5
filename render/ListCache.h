#pragma once
// What the fragment lists in the node buffer were built from (RendererSettings::
// reuseUnchangedLists), with the figures of that build: a frame whose list inputs are the same
// resolves the kept lists again. The resolve leaves the lists as it found them (long ones
// sorted in place, their new heads written back), so it gives the same fragments in the same
// order.
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <vector>

#include "model/RegionOfInterest.h"
#include "render/FrameStatistics.h"
#include "render/RendererSettings.h"

namespace diaphane::render {

struct RenderFrame;

class ListCache {
 public:
  struct Inputs {
    glm::mat4 viewProjection{1.0F};
    glm::ivec2 size{0};
    std::vector<std::size_t> drawn;
    std::vector<std::uint8_t> levels;  // of the drawn segments' meshes
    std::vector<glm::vec4> colors;     // of the drawn segments, with their opacities
    bool depthPrePass = false;
    bool clipMeshes = false;
    RegionOfInterest roi;  // only when clipMeshes
    std::uint64_t nodeBudgetBytes = 0;
    std::uint64_t maxChunkBytes = 0;
    bool operator==(const Inputs&) const = default;
  };

  [[nodiscard]] static Inputs inputsOf(const RenderFrame& frame,
                                       const std::vector<std::size_t>& drawn,
                                       const RendererSettings& settings);

  // Copies the kept build's list figures into `statistics` when `inputs` are what it was made
  // from; false (nothing copied) otherwise.
  [[nodiscard]] bool restore(const Inputs& inputs, FrameStatistics& statistics) const;
  void remember(Inputs inputs, const FrameStatistics& statistics);
  // The lists may no longer be there: a new case, new frame targets, another pass in the buffer.
  void forget() { kept_.reset(); }

 private:
  struct Kept {
    Inputs inputs;
    FrameStatistics statistics;
  };
  std::optional<Kept> kept_;
};

}  // namespace diaphane::render
