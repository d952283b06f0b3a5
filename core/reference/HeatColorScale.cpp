#include "reference/HeatColorScale.h"

#include <algorithm>
#include <array>

namespace diaphane::reference {
namespace {

constexpr std::array<glm::dvec3, 5> kStops{
    {{0.05, 0.05, 0.45}, {0.0, 0.55, 1.0}, {0.1, 0.85, 0.3}, {1.0, 0.85, 0.0}, {0.9, 0.1, 0.05}}};

}  // namespace

glm::dvec3 HeatColorScale::color(std::uint32_t count, std::uint32_t maxCount) {
  // One fragment is the bottom of the scale and the frame's maximum its top.
  const double x = maxCount > 1
                       ? std::clamp((static_cast<double>(count) - 1.0) / (maxCount - 1.0), 0.0, 1.0)
                       : 0.0;
  const double position = x * static_cast<double>(kStops.size() - 1);
  const auto lower = std::min(static_cast<std::size_t>(position), kStops.size() - 2);
  return glm::mix(kStops[lower], kStops[lower + 1], position - static_cast<double>(lower));
}

}  // namespace diaphane::reference
