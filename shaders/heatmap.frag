// Depth-complexity mode, second step: colours each pixel's fragment count on the heat scale,
// against the frame's maximum that the resolve gathered.
#include "heat.glsl"
layout(r32ui, binding = IMAGE_COUNTS) uniform readonly uimage2D uCounts;
layout(std430, binding = SSBO_LIST_STATISTICS) buffer ListStatistics {
  uint maxListLength;
  uint nonEmptyPixels;
  uint pixelsPastLayerLimit;
};
uniform vec3 uBackground;
out vec4 outColor;

void main() {
  uint count = imageLoad(uCounts, ivec2(gl_FragCoord.xy)).r;
  outColor = vec4(count == 0u ? uBackground : heatColor(count, maxListLength), 1.0);
}
