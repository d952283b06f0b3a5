#pragma once
// How many volume samples one frame's rays hold: per pixel, the ray's length inside the volume
// box, the ROI and the view (up to the far plane), over the step, rounded up. That is what a
// march without empty-space skipping or early stop classifies, so the resolve's samples per
// second from it count the samples it skipped as covered (its effective rate).
#include <cstdint>
#include <glm/glm.hpp>

#include "model/Case.h"

namespace diaphane::bench {

class RaySampleCount {
 public:
  [[nodiscard]] static std::uint64_t of(const Case& shownCase, const VisualState& state,
                                        const glm::dmat4& viewProjection, glm::ivec2 size,
                                        double stepMm);
};

}  // namespace diaphane::bench
