#pragma once
// Global colour adjustment of the volume image, applied through HSB (hue, saturation,
// brightness) to each sample's colour. The defaults change nothing.
namespace diaphane {

struct ColorAdjustment {
  double hueDegrees = 0.0;  // added to the hue, wraps around
  double saturation = 1.0;  // multiplies the saturation, >= 0
  double brightness = 0.0;  // added to the brightness, -1..1
  double contrast = 1.0;    // scales brightness about 0.5, >= 0
  bool operator==(const ColorAdjustment&) const = default;
  [[nodiscard]] bool isIdentity() const { return *this == ColorAdjustment{}; }
};

}  // namespace diaphane
