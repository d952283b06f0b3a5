// Pass 2: one resolve per pixel. Sorts the pixel's fragment list, clips the ray to the volume box
// and the ROI, and marches front to back, compositing every mesh fragment exactly at its depth
// (the step it falls in is split there). The sampling rules are in docs/rendering.md and are
// shared with the CPU reference, core/reference/ReferenceRenderer.cpp.
#include "compositing.glsl"
#include "ray.glsl"
#include "roi.glsl"
#include "shading.glsl"
#include "classification.glsl"
#include "fraglist.glsl"

const int kModeComposite = 0;        // meshes only, hybrid or volume only
const int kModeMaximumIntensity = 1;
const int kModeDepthComplexity = 2;

uniform int uMode;
uniform bool uUseLists;
uniform bool uHasVolume;
uniform bool uGradientShading;
uniform bool uJitter;
uniform bool uEarlyStop;
uniform uint uJitterSeed;
uniform float uStepMm;
uniform float uUnitDistanceMm;
uniform vec3 uBackground;
uniform mat4 uPatientToIndex;
uniform vec3 uDimensions;
uniform mat4 uViewProjection;  // the paper variant compares depths in clip space

layout(r32ui, binding = 0) uniform coherent uimage2D uHeads;
layout(r32ui, binding = 1) uniform writeonly uimage2D uCounts;
layout(std430, binding = 5) buffer ListStatistics {
  uint maxListLength;
  uint nonEmptyPixels;
};

out vec4 outColor;

vec2 volumeInterval(Ray ray) {
  if (!uHasVolume) return vec2(1.0, -1.0);
  vec3 origin = (uPatientToIndex * vec4(ray.origin, 1.0)).xyz;
  vec3 direction = (uPatientToIndex * vec4(ray.direction, 0.0)).xyz;
  vec2 box = intersectBox(origin, direction, vec3(-0.5), uDimensions - 0.5);
  vec2 roi = intersectRoi(ray);
  return vec2(max(max(box.x, roi.x), 0.0), min(min(box.y, roi.y), ray.farT));
}

vec3 textureCoordinate(Ray ray, float t) {
  return (uPatientToTexture * vec4(ray.origin + ray.direction * t, 1.0)).xyz;
}

vec4 volumeSample(Ray ray, float t) {
  vec3 tc = textureCoordinate(ray, t);
  vec4 classified = classify(sampleHu(tc));
  if (!uGradientShading || classified.a <= 0.0) return classified;
  return shadePremultiplied(classified, patientGradient(tc), -ray.direction);
}

void addVolume(inout vec4 accumulated, vec4 classified, float lengthMm) {
  if (lengthMm <= 0.0 || classified.a <= 0.0) return;
  over(accumulated, correctOpacity(classified, lengthMm, uUnitDistanceMm));
}

bool mayStop(vec4 accumulated) { return uEarlyStop && restCannotChange8Bit(accumulated); }

vec4 composite(Ray ray, float jitter) {
  vec4 accumulated = vec4(0.0);
  vec2 interval = volumeInterval(ray);
  if (interval.y > interval.x) {
    while (hasNext && nextDepth < interval.x) {
      over(accumulated, nextColor);
      advance();
      if (mayStop(accumulated)) return accumulated;
    }
    float start = interval.x;
    for (int k = 0; start < interval.y; ++k) {
      float end = min(interval.x + (jitter + float(k)) * uStepMm, interval.y);
      if (end <= start) continue;
      vec4 classified = volumeSample(ray, 0.5 * (start + end));
      float from = start;
      while (hasNext && nextDepth < end) {
        addVolume(accumulated, classified, nextDepth - from);
        over(accumulated, nextColor);
        from = nextDepth;
        advance();
      }
      addVolume(accumulated, classified, end - from);
      start = end;
      if (mayStop(accumulated)) return accumulated;
    }
  }
  while (hasNext) {
    over(accumulated, nextColor);
    advance();
    if (mayStop(accumulated)) return accumulated;
  }
  return accumulated;
}

vec3 maximumIntensity(Ray ray) {
  vec2 interval = volumeInterval(ray);
  if (!(interval.y > interval.x)) return uBackground;
  float maximum = -1e30;
  float start = interval.x;
  for (int k = 0; start < interval.y; ++k) {
    float end = min(interval.x + float(k) * uStepMm, interval.y);
    if (end <= start) continue;
    maximum = max(maximum, sampleHu(textureCoordinate(ray, 0.5 * (start + end))));
    start = end;
  }
  return classify(maximum).rgb;
}

#ifdef PAPER_VARIANT
// The paper's Algorithm 2 as written, for the benchmark only: depths compared in clip space,
// at most one mesh node per step, `A += a`, and the back-to-front blend equation used front to
// back. Nodes outside the volume's steps are never reached.
float clipDepth(vec3 patient) {
  vec4 clip = uViewProjection * vec4(patient, 1.0);
  return clip.z / clip.w;
}

vec4 paperComposite(Ray ray, float jitter) {
  vec2 interval = volumeInterval(ray);
  vec3 color = vec3(0.0);
  float alpha = 0.0;
  if (!(interval.y > interval.x)) return vec4(0.0);
  int steps = int(ceil((interval.y - interval.x) / uStepMm));
  for (int i = 0; i < steps; ++i) {
    float t = interval.x + (float(i) + jitter) * uStepMm;
    if (hasNext && clipDepth(ray.origin + ray.direction * t) > clipDepth(ray.origin + ray.direction * nextDepth)) {
      float a = nextColor.a;
      color = color * (1.0 - a) + (a > 0.0 ? nextColor.rgb / a : vec3(0.0)) * a;
      alpha += a;
      advance();
    }
    vec4 classified = correctOpacity(volumeSample(ray, min(t, interval.y)), uStepMm, uUnitDistanceMm);
    color = color * (1.0 - classified.a) + (classified.a > 0.0 ? classified.rgb / classified.a : vec3(0.0)) * classified.a;
    alpha += classified.a;
  }
  return vec4(color, clamp(alpha, 0.0, 1.0));
}
#endif

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  Ray ray = pixelRay(gl_FragCoord.xy);
  beginList(uUseLists ? imageLoad(uHeads, pixel).r : kEndOfList);
  if (listLength > 0u) {
    atomicMax(maxListLength, listLength);
    atomicAdd(nonEmptyPixels, 1u);
  }
  if (uMode == kModeDepthComplexity) {
    imageStore(uCounts, pixel, uvec4(listLength));
    outColor = vec4(uBackground, 1.0);
    return;
  }
  if (uMode == kModeMaximumIntensity) {
    outColor = vec4(maximumIntensity(ray), 1.0);
    return;
  }
  float jitter = uJitter ? jitterOffset(uint(pixel.x), uint(pixel.y), uJitterSeed) : 0.0;
#ifdef PAPER_VARIANT
  vec4 accumulated = paperComposite(ray, jitter);
#else
  vec4 accumulated = composite(ray, jitter);
#endif
  outColor = vec4(accumulated.rgb + (1.0 - accumulated.a) * uBackground, 1.0);
}
