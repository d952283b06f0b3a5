#pragma once
// A VtkPeerRenderer at one point of the benchmark (state, size, step), as a member of
// GlFrameTimer's rounds: each round renders one of its frames between ours.
#include <glm/glm.hpp>

#include "InterleavedPeer.h"
#include "PeerFrame.h"
#include "VtkPeerRenderer.h"
#include "model/VisualState.h"

namespace diaphane::bench {

class VtkInterleavedPeer final : public InterleavedPeer {
 public:
  // Keeps a reference to `peer`, which must outlive this.
  VtkInterleavedPeer(VtkPeerRenderer& peer, const VisualState& state, glm::ivec2 size,
                     double stepMm);

  [[nodiscard]] double timedFrame(const Camera& camera) override;
  // One frame with its image, for the error.
  [[nodiscard]] PeerFrame frame(const Camera& camera);

 private:
  VtkPeerRenderer& peer_;
  VisualState state_;
  glm::ivec2 size_;
  double stepMm_;
};

}  // namespace diaphane::bench
