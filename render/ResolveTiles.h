#pragma once
// The tiles a frame's resolve is cut into when it is rendered in pieces, and the order they are
// taken in. A tile is 16 x 2 workgroups (128 x 16 pixels; llvmpipe spends about 45 µs on each
// dispatch, a few per cent of a frame at this size). The order is scattered over the frame (a
// stride of about 0.618 of the count, coprime with it), so that consecutive tiles cost alike
// wherever the volume is dense or empty, and a piece sized from the tiles before it keeps to its
// slice of time.
#include <QOpenGLFunctions_4_5_Core>
#include <cstdint>
#include <glm/glm.hpp>

namespace diaphane::render {

class ResolveTiles {
 public:
  static constexpr GLuint kWorkgroupSize = 8;  // resolve.comp's local size, in x and y
  static constexpr glm::uvec2 kTileWorkgroups{16, 2};

  struct Tile {
    glm::ivec2 origin{0};  // in pixels
    glm::uvec2 workgroups{0};
  };

  explicit ResolveTiles(glm::ivec2 size);

  [[nodiscard]] std::uint64_t count() const { return columns_ * rows_; }
  // The i-th tile in the scattered order, for i below count().
  [[nodiscard]] Tile tile(std::uint64_t i) const;
  // The whole frame as one dispatch.
  [[nodiscard]] Tile whole() const;

 private:
  glm::uvec2 grid_;  // workgroups over the frame
  std::uint64_t columns_;
  std::uint64_t rows_;
  std::uint64_t stride_;
};

}  // namespace diaphane::render
