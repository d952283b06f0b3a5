#pragma once
// The fine CPU reference of one view, on every pixel or, for large images, on a random subset
// of pixels (seeded, so every method is measured on the same ones): the error of an image is
// then estimated from those pixels.
#include <cstdint>
#include <vector>

#include "model/Camera.h"
#include "model/Case.h"
#include "reference/ImageDifference.h"
#include "reference/ReferenceRenderer.h"

namespace diaphane::bench {

class ReferenceSample {
 public:
  // At most `maxPixels` pixels of a `size` image, rendered with the fine reference settings.
  ReferenceSample(const reference::ReferenceRenderer& renderer, const Case& sceneCase,
                  const VisualState& state, const Camera& camera, glm::ivec2 size,
                  std::size_t maxPixels);

  // The error of a top-down RGBA8 image of the same view and size, on the sampled pixels.
  [[nodiscard]] reference::ImageDifference errorOf(
      const std::vector<std::uint8_t>& rgbaTopDown) const;
  [[nodiscard]] std::size_t pixelCount() const { return pixels_.size(); }
  [[nodiscard]] double milliseconds() const { return milliseconds_; }
  [[nodiscard]] double stepMm() const { return stepMm_; }

 private:
  glm::ivec2 size_;
  std::vector<glm::ivec2> pixels_;      // bottom-up
  std::vector<std::uint8_t> expected_;  // RGBA8 per sampled pixel
  double milliseconds_ = 0.0;
  double stepMm_ = 0.0;
};

}  // namespace diaphane::bench
