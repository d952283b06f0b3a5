#pragma once
// RGB <-> HSB (hue, saturation, brightness; also called HSV) and the colour adjustment applied
// through it. The renderer bakes the result into its classification table, so this is the one
// implementation both the GPU and the CPU reference use.
#include <glm/glm.hpp>

#include "model/ColorAdjustment.h"

namespace diaphane::reference {

class HsbColor {
 public:
  // rgb 0..1 -> (hue in degrees 0..360, saturation 0..1, brightness 0..1).
  [[nodiscard]] static glm::dvec3 fromRgb(const glm::dvec3& rgb);
  [[nodiscard]] static glm::dvec3 toRgb(const glm::dvec3& hsb);
  // Hue rotated, saturation scaled, brightness shifted, then contrast about 0.5; clamped 0..1.
  [[nodiscard]] static glm::dvec3 adjust(const glm::dvec3& rgb, const ColorAdjustment& adjustment);
};

}  // namespace diaphane::reference
