#pragma once
// The transfer function: RGBA control points over HU, piecewise linear between them. Colours are
// sRGB 0..1 (straight, not premultiplied); alpha is the opacity of a slab one `unitDistanceMm`
// thick, so the image does not change with the ray step. When switched off, the volume is drawn
// in greyscale through the window, with `greyscaleOpacity` as the alpha of a white voxel.
#include <glm/glm.hpp>
#include <vector>

namespace diaphane {

struct TransferFunctionPoint {
  double hu = 0.0;
  glm::vec4 rgba{0.0F};
  bool operator==(const TransferFunctionPoint&) const = default;
};

struct TransferFunction {
  bool enabled = true;
  std::vector<TransferFunctionPoint> points;  // sorted by hu; ties make a step
  double unitDistanceMm = 1.0;
  float greyscaleOpacity = 0.05F;
  bool operator==(const TransferFunction&) const = default;

  // A soft-tissue / bone preset for CT, used for new cases.
  [[nodiscard]] static TransferFunction ctSoftTissue();
  // CT presets for one tissue each: bone alone; contrast-filled vessels (with bone, which
  // overlaps them in HU); the lung parenchyma with soft tissue cleared.
  [[nodiscard]] static TransferFunction ctBone();
  [[nodiscard]] static TransferFunction ctVessels();
  [[nodiscard]] static TransferFunction ctLung();
  // A ramp over typical MR intensities. MR values have no fixed scale (unlike HU), so this is
  // a starting point to adjust, not a tissue classification.
  [[nodiscard]] static TransferFunction mrDefault();
};

}  // namespace diaphane
