#pragma once
// One frame of a benchmark peer (VtkPeerRenderer): the image and what it cost.
#include <cstdint>
#include <vector>

namespace diaphane::bench {

struct PeerFrame {
  std::vector<std::uint8_t> rgba8TopDown;  // width x height RGBA8, first row at the top, alpha 255
  double wallMs = 0.0;  // glFinish, Render(), glFinish in the peer's context (not the read-back)
};

}  // namespace diaphane::bench
