// The depth-complexity colour scale. CPU twin: core/reference/HeatColorScale.cpp.
#ifndef DIAPHANE_HEAT_GLSL
#define DIAPHANE_HEAT_GLSL

vec3 heatColor(uint count, uint maxCount) {
  const vec3 stops[5] = vec3[5](vec3(0.05, 0.05, 0.45), vec3(0.0, 0.55, 1.0), vec3(0.1, 0.85, 0.3),
                                vec3(1.0, 0.85, 0.0), vec3(0.9, 0.1, 0.05));
  // One fragment is the bottom of the scale and the frame's maximum its top.
  float x = maxCount > 1u ? clamp((float(count) - 1.0) / (float(maxCount) - 1.0), 0.0, 1.0) : 0.0;
  float position = x * 4.0;
  int lower = min(int(position), 3);
  return mix(stops[lower], stops[lower + 1], position - float(lower));
}

#endif
