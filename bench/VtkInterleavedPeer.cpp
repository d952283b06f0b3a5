#include "VtkInterleavedPeer.h"

namespace diaphane::bench {

VtkInterleavedPeer::VtkInterleavedPeer(VtkPeerRenderer& peer, const VisualState& state,
                                       glm::ivec2 size, double stepMm)
    : peer_(peer), state_(state), size_(size), stepMm_(stepMm) {}

double VtkInterleavedPeer::timedFrame(const Camera& camera) { return frame(camera).wallMs; }

PeerFrame VtkInterleavedPeer::frame(const Camera& camera) {
  return peer_.render(state_, camera, size_, stepMm_);
}

}  // namespace diaphane::bench
