// Pre-integrated classification (docs/rendering.md, "Pre-integration"): a piece whose HU runs
// linearly from its front to its back sample, looked up in tables over (front HU, back HU) for
// the lengths step, step / 2, ... (one layer each, stacked in one RGBA32F 2D texture) built on
// the CPU. CPU twin: core/reference/PreintegrationTable (entry, piece); keep the two in step.
#ifndef DIAPHANE_PREINTEGRATION_GLSL
#define DIAPHANE_PREINTEGRATION_GLSL

#include "classification.glsl"
#include "compositing.glsl"

const int kPreintegrationLengths = 5;
const float kPreintegrationLengthTolerance = 1.0 / 4096.0;
const int kPreintegrationMaxWholeSteps = 64;

layout(binding = TEXTURE_PREINTEGRATION) uniform sampler2D uPreintegration;
uniform float uPreintegrationFirstHu;
uniform float uPreintegrationLastHu;
uniform float uPreintegrationCellHu;
uniform int uPreintegrationCells;
uniform float uPreintegrationStepMm;

vec4 preintegrationNode(int layer, int front, int back) {
  return texelFetch(uPreintegration, ivec2(front, layer * (uPreintegrationCells + 1) + back), 0);
}

// Bilinear between the float nodes of one layer, by hand like classify().
vec4 preintegratedEntry(int layer, float frontHu, float backHu) {
  float last = float(uPreintegrationCells);
  float front = clamp((frontHu - uPreintegrationFirstHu) / uPreintegrationCellHu, 0.0, last);
  float back = clamp((backHu - uPreintegrationFirstHu) / uPreintegrationCellHu, 0.0, last);
  int i = min(int(front), uPreintegrationCells - 1);
  int j = min(int(back), uPreintegrationCells - 1);
  float fi = front - float(i);
  vec4 low = mix(preintegrationNode(layer, i, j), preintegrationNode(layer, i + 1, j), fi);
  vec4 high = mix(preintegrationNode(layer, i, j + 1), preintegrationNode(layer, i + 1, j + 1), fi);
  return mix(low, high, back - float(j));
}

vec4 preintegrationMidpoint(float hu, float lengthMm) {
  return correctOpacity(classify(hu), lengthMm, uUnitDistanceMm);
}

float preintegrationLength(int layer) { return uPreintegrationStepMm * exp2(-float(layer)); }

// A part inside the window, composed of table lengths (largest first) and a short remainder
// from the shortest table, its opacity corrected to its length.
vec4 preintegratedParts(float frontHu, float huPerMm, float partMm) {
  vec4 result = vec4(0.0);
  float rest = partMm;
  float hu = frontHu;
  for (int layer = 0; layer < kPreintegrationLengths; ++layer) {
    float len = preintegrationLength(layer);
    int most = layer == 0 ? kPreintegrationMaxWholeSteps : 1;
    for (int taken = 0; taken < most && rest >= len * (1.0 - kPreintegrationLengthTolerance); ++taken) {
      float part = min(rest, len);
      over(result, preintegratedEntry(layer, hu, hu + huPerMm * part));
      hu += huPerMm * part;
      rest -= part;
    }
  }
  float shortest = preintegrationLength(kPreintegrationLengths - 1);
  if (rest > kPreintegrationLengthTolerance * shortest) {
    over(result, correctOpacity(preintegratedEntry(kPreintegrationLengths - 1, hu, hu + huPerMm * rest),
                                rest, shortest));
  }
  return result;
}

// Premultiplied RGBA of a piece lengthMm long whose HU runs linearly from frontHu to backHu.
vec4 preintegratedPiece(float frontHu, float backHu, float lengthMm) {
  if (!(lengthMm > 0.0)) return vec4(0.0);
  float change = backHu - frontHu;
  if (abs(change) < uPreintegrationCellHu) return preintegrationMidpoint(0.5 * (frontHu + backHu), lengthMm);
  // Outside the window every HU is transparent: only the part inside it is integrated.
  float toLow = (uPreintegrationFirstHu - frontHu) / change;
  float toHigh = (uPreintegrationLastHu - frontHu) / change;
  float from = max(0.0, min(toLow, toHigh));
  float to = min(1.0, max(toLow, toHigh));
  if (!(to > from)) return vec4(0.0);
  return preintegratedParts(frontHu + from * change, change / lengthMm, (to - from) * lengthMm);
}

#endif
