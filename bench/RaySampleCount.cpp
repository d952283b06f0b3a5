#include "RaySampleCount.h"

#include <algorithm>
#include <cmath>

#include "reference/PixelRay.h"
#include "reference/RayClipper.h"

namespace diaphane::bench {

std::uint64_t RaySampleCount::of(const Case& shownCase, const VisualState& state,
                                 const glm::dmat4& viewProjection, glm::ivec2 size, double stepMm) {
  if (!shownCase.volume || !(stepMm > 0.0)) return 0;
  const Volume& volume = *shownCase.volume;
  const glm::dmat4 inverse = glm::inverse(viewProjection);
  const glm::dmat4 patientToIndex = volume.patientToIndex();
  std::uint64_t samples = 0;
  for (int y = 0; y < size.y; ++y) {
    for (int x = 0; x < size.x; ++x) {
      using reference::RayClipper;
      const reference::PixelRay ray =
          reference::PixelRay::through({x + 0.5, y + 0.5}, size, inverse);
      reference::RayInterval interval =
          RayClipper::intersect(RayClipper::volumeBox(ray, patientToIndex, volume.dimensions()),
                                RayClipper::roi(ray, state.roi));
      interval = RayClipper::intersect(interval, {0.0, ray.farT});
      if (interval.empty()) continue;
      samples += static_cast<std::uint64_t>(std::ceil((interval.exit - interval.enter) / stepMm));
    }
  }
  return samples;
}

}  // namespace diaphane::bench
