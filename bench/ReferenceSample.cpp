#include "ReferenceSample.h"

#include <algorithm>
#include <numeric>
#include <random>

#include "TimingSummary.h"
#include "reference/Compositing.h"
#include "reference/ReferenceRenderer.h"

namespace diaphane::bench {
namespace {

std::vector<glm::ivec2> choosePixels(glm::ivec2 size, std::size_t maxPixels) {
  const auto total = static_cast<std::size_t>(size.x) * static_cast<std::size_t>(size.y);
  std::vector<std::size_t> order(total);
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (maxPixels < total) {
    std::mt19937_64 random(0x5eedULL);
    std::shuffle(order.begin(), order.end(), random);
    order.resize(maxPixels);
  }
  std::vector<glm::ivec2> pixels;
  pixels.reserve(order.size());
  for (const std::size_t i : order) {
    pixels.emplace_back(static_cast<int>(i % static_cast<std::size_t>(size.x)),
                        static_cast<int>(i / static_cast<std::size_t>(size.x)));
  }
  return pixels;
}

}  // namespace

ReferenceSample::ReferenceSample(const reference::ReferenceRenderer& renderer,
                                 const Case& sceneCase, const VisualState& state,
                                 const Camera& camera, glm::ivec2 size, std::size_t maxPixels)
    : size_(size), pixels_(choosePixels(size, maxPixels)) {
  reference::ReferenceSettings fine;
  fine.stepMm = reference::ReferenceRenderer::fineStepMm(sceneCase.volume.get());
  stepMm_ = fine.stepMm;
  const glm::dmat4 projection =
      camera.projection(static_cast<double>(size.x) / size.y, sceneCase.sceneBounds());
  const Clock::time_point start = Clock::now();
  const std::vector<glm::dvec3> colors =
      renderer.renderPixels(state, camera.view(), projection, size, fine, pixels_);
  milliseconds_ = millisecondsSince(start);
  expected_.reserve(colors.size() * 4);
  for (const glm::dvec3& color : colors) {
    for (int channel = 0; channel < 3; ++channel)
      expected_.push_back(reference::Compositing::toByte(color[channel]));
    expected_.push_back(255);
  }
}

reference::ImageDifference ReferenceSample::errorOf(
    const std::vector<std::uint8_t>& rgbaTopDown) const {
  std::vector<std::uint8_t> measured;
  measured.reserve(expected_.size());
  for (const glm::ivec2& pixel : pixels_) {
    const auto at = 4U * static_cast<std::size_t>(pixel.x + size_.x * (size_.y - 1 - pixel.y));
    measured.insert(measured.end(), rgbaTopDown.begin() + static_cast<std::ptrdiff_t>(at),
                    rgbaTopDown.begin() + static_cast<std::ptrdiff_t>(at + 4));
  }
  return reference::ImageDifference::between(measured, expected_);
}

}  // namespace diaphane::bench
