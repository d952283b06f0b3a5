#include "PeerRatio.h"

#include <algorithm>
#include <string>

namespace diaphane::bench {
namespace {

bool samePoint(const BenchRecord& a, const BenchRecord& b) {
  return a.scene == b.scene && a.width == b.width && a.height == b.height && a.samples == b.samples;
}

std::optional<TimingSummary> sameStepRatio(const std::vector<BenchRecord>& records,
                                           const BenchRecord& ours, const std::string& peer) {
  const auto theirs = std::find_if(records.begin(), records.end(), [&](const BenchRecord& r) {
    return r.method == peer && samePoint(r, ours);
  });
  if (theirs == records.end()) return std::nullopt;
  return PeerRatio::of(*theirs, ours);
}

}  // namespace

std::optional<TimingSummary> PeerRatio::of(const BenchRecord& peer, const BenchRecord& ours) {
  const std::size_t count = std::min(peer.repetitionMs.size(), ours.repetitionMs.size());
  std::vector<double> ratios;
  for (std::size_t r = 0; r < count; ++r) {
    if (peer.repetitionMs[r] <= 0.0 || ours.repetitionMs[r] <= 0.0) return std::nullopt;
    ratios.push_back(peer.repetitionMs[r] / ours.repetitionMs[r]);
  }
  if (ratios.empty()) return std::nullopt;
  return TimingSummary::of(std::move(ratios));
}

void PeerRatio::fillSameStep(std::vector<BenchRecord>& records) {
  for (BenchRecord& record : records) {
    if (record.method != "diaphane" && record.method != "diaphane-lod") continue;
    record.ratioVsVtk4 = sameStepRatio(records, record, "vtk-ddp-4");
    record.ratioVsVtk20 = sameStepRatio(records, record, "vtk-ddp-20");
  }
}

}  // namespace diaphane::bench
