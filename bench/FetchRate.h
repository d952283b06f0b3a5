#pragma once
// The trilinear fetch rate of this GPU or of llvmpipe, the ceiling the resolve is measured
// against (issue 17): a compute shader marches one ray per invocation, in the resolve's
// workgroup shape, through the case's volume texture as the renderer uploads it (R32F, linear,
// clamp to edge), front to back along the texture's second axis (the anterior view's depth),
// every fetch feeding a sum that is written out so that none is optimised away. No table, no
// compositing, no branches: what the texture unit alone can do.
#include <QOpenGLFunctions_4_5_Core>
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>

namespace diaphane {
class Volume;
}

namespace diaphane::bench {

struct FetchRateResult {
  std::uint64_t fetches = 0;  // per dispatch
  double medianMs = 0.0;      // glFinish, dispatch, glFinish
  [[nodiscard]] double perSecond() const {
    return medianMs > 0.0 ? static_cast<double>(fetches) / (medianMs / 1000.0) : 0.0;
  }
};

class FetchRate {
 public:
  // `rays` invocations of `samples` fetches each, timed `repeats` times after one warm-up.
  [[nodiscard]] static FetchRateResult measure(QOpenGLFunctions_4_5_Core& gl,
                                               std::shared_ptr<const Volume> volume,
                                               glm::ivec2 rays, int samples, int repeats);
};

}  // namespace diaphane::bench
