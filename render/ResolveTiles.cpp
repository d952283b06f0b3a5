#include "render/ResolveTiles.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace diaphane::render {
namespace {

GLuint workgroups(int pixels) {
  return (static_cast<GLuint>(std::max(pixels, 1)) + ResolveTiles::kWorkgroupSize - 1) /
         ResolveTiles::kWorkgroupSize;
}

// The step of the scattered walk: near the golden section of the count, and coprime with it so
// that the walk meets every tile once.
std::uint64_t scatterStride(std::uint64_t count) {
  if (count <= 2) return 1;
  auto stride = static_cast<std::uint64_t>(std::llround(0.6180339887 * static_cast<double>(count)));
  while (std::gcd(stride, count) != 1) ++stride;
  return stride;
}

}  // namespace

ResolveTiles::ResolveTiles(glm::ivec2 size)
    : grid_(workgroups(size.x), workgroups(size.y)),
      columns_((grid_.x + kTileWorkgroups.x - 1) / kTileWorkgroups.x),
      rows_((grid_.y + kTileWorkgroups.y - 1) / kTileWorkgroups.y),
      stride_(scatterStride(columns_ * rows_)) {}

ResolveTiles::Tile ResolveTiles::tile(std::uint64_t i) const {
  const std::uint64_t index = (i * stride_) % count();
  const glm::uvec2 first(static_cast<GLuint>(index % columns_) * kTileWorkgroups.x,
                         static_cast<GLuint>(index / columns_) * kTileWorkgroups.y);
  Tile tile;
  tile.origin = glm::ivec2(first * kWorkgroupSize);
  tile.workgroups = glm::min(kTileWorkgroups, grid_ - first);
  return tile;
}

ResolveTiles::Tile ResolveTiles::whole() const { return {glm::ivec2(0), grid_}; }

}  // namespace diaphane::render
