// Pass 2: one resolve per pixel. Sorts the pixel's fragment list, clips the ray to the volume box
// and the ROI, and marches front to back, compositing every mesh fragment exactly at its depth
// (the step it falls in is split there). Runs of steps through bricks that classify as
// transparent are left out in whole steps (snippets/emptyspace.glsl); fragments inside them are
// still composited at their depth.
//
// A compute shader writing an RGBA8 image that the renderer blits to the target, because
// llvmpipe (Mesa 22.3) miscompiles the same code as a fragment shader (a list's second walk
// stops after one node in some 4x2 pixel groups). The sampling rules are in docs/rendering.md
// and are shared with the CPU reference, core/reference/ReferenceRenderer.cpp.
#include "compositing.glsl"
#include "ray.glsl"
#include "roi.glsl"
#include "shading.glsl"
#include "classification.glsl"
#include "preintegration.glsl"
#include "fraglist.glsl"
#include "emptyspace.glsl"

const int kModeComposite = 0;        // meshes only, hybrid or volume only
const int kModeMaximumIntensity = 1;
const int kModeDepthComplexity = 2;

// Past this many fragments in one pixel, llvmpipe's 65 535-iteration loop limit can cut the list
// short (see snippets/fraglist.glsl); such pixels are counted so that the UI can say so.
const uint kLayerLimit = 4096u;

uniform int uMode;
uniform bool uUseLists;
uniform bool uOpaqueSurfaces;  // no lists: the nearest opaque fragment per pixel, in uSurfaces
uniform bool uHasVolume;
// A compile-time choice, as pre-integration below: llvmpipe would take the gradient's six fetches
// under a mask at every sample of a march without shading.
#ifdef GRADIENT_SHADING
const bool kGradientShading = true;
#else
const bool kGradientShading = false;
#endif
uniform bool uJitter;
uniform bool uEarlyStop;
// Pieces from the HU at both ends (preintegration.glsl): a compile-time choice, so that the
// midpoint rule's march carries none of it.
#ifdef PREINTEGRATED
const bool kPreintegrated = true;
#else
const bool kPreintegrated = false;
#endif
uniform uint uJitterSeed;
uniform float uStepMm;
uniform vec3 uBackground;
uniform mat4 uPatientToIndex;
uniform vec3 uDimensions;
uniform mat4 uViewProjection;  // the paper variant compares depths in clip space

layout(r32ui, binding = IMAGE_HEADS) uniform uimage2D uHeads;  // written back where a sort moved the head
layout(r32ui, binding = IMAGE_COUNTS) uniform writeonly uimage2D uCounts;
layout(std430, binding = SSBO_LIST_STATISTICS) buffer ListStatistics {
  uint maxListLength;
  uint nonEmptyPixels;
  uint pixelsPastLayerLimit;
};

layout(rgba8, binding = IMAGE_OUTPUT) uniform writeonly image2D uOutput;
layout(rg32ui, binding = IMAGE_SURFACES) uniform readonly uimage2D uSurfaces;
uniform ivec2 uSize;
uniform ivec2 uTileOrigin;  // the first pixel of this dispatch (the frame is resolved in bands)

IndexRay toIndexRay(Ray ray) {
  return IndexRay((uPatientToIndex * vec4(ray.origin, 1.0)).xyz, (uPatientToIndex * vec4(ray.direction, 0.0)).xyz);
}

vec2 volumeInterval(Ray ray, IndexRay indexRay) {
  vec2 box = intersectBox(indexRay.origin, indexRay.direction, vec3(-0.5), uDimensions - 0.5);
  vec2 roi = intersectRoi(ray);
  vec2 interval = vec2(max(max(box.x, roi.x), 0.0), min(min(box.y, roi.y), ray.farT));
  return uHasVolume ? interval : vec2(1.0, -1.0);
}

// The ray in texture coordinates, made once per pixel: an affine map keeps t, and a sample's
// coordinate is then one multiply-add per axis instead of a matrix product at every step.
struct TextureRay {
  vec3 origin;
  vec3 direction;
};

TextureRay toTextureRay(Ray ray) {
  return TextureRay((uPatientToTexture * vec4(ray.origin, 1.0)).xyz, (uPatientToTexture * vec4(ray.direction, 0.0)).xyz);
}

vec3 textureCoordinate(TextureRay ray, float t) { return ray.origin + ray.direction * t; }

vec4 volumeSample(Ray ray, TextureRay textureRay, float t) {
  vec3 tc = textureCoordinate(textureRay, t);
  vec4 classified = classify(sampleHu(tc));
  if (kGradientShading && classified.a > 0.0) {
    classified = shadePremultiplied(classified, patientGradient(tc), -ray.direction);
  }
  return classified;
}

void addVolume(inout vec4 accumulated, vec4 classified, float lengthMm) {
  if (lengthMm > 0.0 && classified.a > 0.0) {
    over(accumulated, correctOpacity(classified, lengthMm, uUnitDistanceMm));
  }
}

bool mayStop(vec4 accumulated) { return uEarlyStop && restCannotChange8Bit(accumulated); }

// Where step k of the march ends before the interval's end clips it. `precise`, so that the
// march and the empty-space jump below compute it with the same rounding.
float stepEnd(float first, float jitter, int k) {
  precise float end = first + (jitter + float(k)) * uStepMm;
  return end;
}

// The last step after step k that the march may leave out: every step up to it samples the same
// empty brick (its middle before brickEnd), holds no mesh fragment and ends before the interval
// does, so leaving them out changes no bit. Returns k when there is none.
// Pre-integrated steps read the HU at both ends, so each must end in the brick as well.
int lastStepInEmptyBrick(int k, vec2 interval, float jitter, float brickEnd, float fragmentDepth) {
  float byBrick = (brickEnd - interval.x) / uStepMm - jitter + (kPreintegrated ? 0.0 : 0.5);
  float byLimit = (min(fragmentDepth, interval.y) - interval.x) / uStepMm - jitter;
  float bound = min(byBrick, byLimit);
  if (!(bound > float(k + 1))) return k;
  int m = int(bound);
  for (int tries = 0; tries < 3 && m > k; ++tries, --m) {  // the estimate is off by one at most
    float end = stepEnd(interval.x, jitter, m);
    float middle = 0.5 * (stepEnd(interval.x, jitter, m - 1) + end);
    bool inBrick = kPreintegrated ? end <= brickEnd : middle < brickEnd;
    if (inBrick && end <= fragmentDepth && end < interval.y) return m;
  }
  return k;
}

// One part [from, to] of the pre-integrated piece [start, end], its HU ends interpolated
// linearly between the piece's; shaded with the gradient at the piece's midpoint, taken once.
void addPreintegratedPart(inout vec4 accumulated, Ray ray, TextureRay textureRay, vec4 piece,
                          float from, float to, inout bool shaded, inout vec3 gradient) {
  float span = piece.y - piece.x;
  vec4 part = preintegratedPiece(mix(piece.z, piece.w, (from - piece.x) / span),
                                 mix(piece.z, piece.w, (to - piece.x) / span), to - from);
  if (part.a > 0.0) {
    if (kGradientShading) {
      if (!shaded) gradient = patientGradient(textureCoordinate(textureRay, 0.5 * (piece.x + piece.y)));
      shaded = true;
      part = shadePremultiplied(part, gradient, -ray.direction);
    }
    over(accumulated, part);
  }
}

// A pre-integrated piece (start, end, front HU, back HU) with the fragments inside it, each
// composited at its depth between the piece's parts. An empty piece adds its fragments only.
void marchPreintegratedPiece(inout vec4 accumulated, inout FragmentCursor fragment, Ray ray,
                             TextureRay textureRay, vec4 piece, bool empty) {
  bool shaded = false;
  vec3 gradient = vec3(0.0);
  float from = piece.x;
  while (fragment.valid && fragment.depth < piece.y) {
    if (!empty) addPreintegratedPart(accumulated, ray, textureRay, piece, from, fragment.depth, shaded, gradient);
    over(accumulated, cursorColor(fragment));
    from = fragment.depth;
    advance(fragment);
  }
  if (!empty && piece.y > from) addPreintegratedPart(accumulated, ray, textureRay, piece, from, piece.y, shaded, gradient);
}

vec4 composite(Ray ray, float jitter, inout FragmentCursor fragment) {
  vec4 accumulated = vec4(0.0);
  bool stopped = false;
  IndexRay indexRay = toIndexRay(ray);
  TextureRay textureRay = toTextureRay(ray);
  vec2 interval = volumeInterval(ray, indexRay);
  if (interval.y > interval.x) {
    while (fragment.valid && fragment.depth < interval.x && !stopped) {
      over(accumulated, cursorColor(fragment));
      advance(fragment);
      stopped = mayStop(accumulated);
    }
    float occupiedUntil = -3.0e38;  // steps before this t lie in a brick known to contribute
    vec2 occupied = occupiedInterval(indexRay);
    float start = interval.x;
    float frontHu = 0.0;  // pre-integration: the HU at `start`, when haveFront
    bool haveFront = false;
    for (int k = 0; start < interval.y && !stopped; ++k) {
      float end = min(stepEnd(interval.x, jitter, k), interval.y);
      if (end > start) {
        float middle = 0.5 * (start + end);
        // The midpoint rule samples the middle; pre-integration both ends, so its step is empty
        // only when it starts and ends in the same empty brick.
        float probe = kPreintegrated ? start : middle;
        float brickEnd = probe;
        bool empty = false;
        if (uSkipEmpty && !(probe < occupiedUntil)) {
          empty = emptyAt(indexRay, probe, uDimensions, occupied, brickEnd);
          if (kPreintegrated && empty && end > brickEnd) {
            empty = false;
          } else if (!empty) {
            occupiedUntil = brickEnd;
          }
        }
        if (kPreintegrated) {
          float backHu = 0.0;
          if (!empty) {
            if (!haveFront) frontHu = sampleHu(textureCoordinate(textureRay, start));
            backHu = sampleHu(textureCoordinate(textureRay, end));
          }
          marchPreintegratedPiece(accumulated, fragment, ray, textureRay, vec4(start, end, frontHu, backHu), empty);
          frontHu = backHu;
          haveFront = !empty;
        } else {
          vec4 value = empty ? vec4(0.0) : volumeSample(ray, textureRay, middle);
          float from = start;
          while (fragment.valid && fragment.depth < end) {
            addVolume(accumulated, value, fragment.depth - from);
            over(accumulated, cursorColor(fragment));
            from = fragment.depth;
            advance(fragment);
          }
          addVolume(accumulated, value, end - from);
        }
        start = end;
        stopped = mayStop(accumulated);
        if (empty && !stopped) {
          int last = lastStepInEmptyBrick(k, interval, jitter, brickEnd, fragment.valid ? fragment.depth : 3.0e38);
          if (last > k) {
            k = last;
            start = stepEnd(interval.x, jitter, k);
          }
        }
      }
    }
  }
  while (fragment.valid && !stopped) {
    over(accumulated, cursorColor(fragment));
    advance(fragment);
    stopped = mayStop(accumulated);
  }
  return accumulated;
}

vec3 maximumIntensity(Ray ray) {
  vec2 interval = volumeInterval(ray, toIndexRay(ray));
  TextureRay textureRay = toTextureRay(ray);
  float maximum = -1e30;
  float start = interval.x;
  for (int k = 0; start < interval.y; ++k) {
    float end = min(interval.x + float(k) * uStepMm, interval.y);
    if (end > start) {
      maximum = max(maximum, sampleHu(textureCoordinate(textureRay, 0.5 * (start + end))));
      start = end;
    }
  }
  return interval.y > interval.x ? classify(maximum).rgb : uBackground;
}

#ifdef PAPER_VARIANT
// The paper's Algorithm 2 as written, for the benchmark only: depths compared in clip space,
// at most one mesh node per step, `A += a`, and the back-to-front blend equation used front to
// back. Nodes outside the volume's steps are never reached.
float clipDepth(vec3 patient) {
  vec4 clip = uViewProjection * vec4(patient, 1.0);
  return clip.z / clip.w;
}

vec4 paperComposite(Ray ray, float jitter, inout FragmentCursor fragment) {
  vec2 interval = volumeInterval(ray, toIndexRay(ray));
  vec3 color = vec3(0.0);
  float alpha = 0.0;
  int steps = interval.y > interval.x ? int(ceil((interval.y - interval.x) / uStepMm)) : 0;
  for (int i = 0; i < steps; ++i) {
    float t = interval.x + (float(i) + jitter) * uStepMm;
    if (fragment.valid && clipDepth(ray.origin + ray.direction * t) > clipDepth(ray.origin + ray.direction * fragment.depth)) {
      vec4 node = cursorColor(fragment);
      color = color * (1.0 - node.a) + (node.a > 0.0 ? node.rgb / node.a : vec3(0.0)) * node.a;
      alpha += node.a;
      advance(fragment);
    }
    vec4 classified = correctOpacity(volumeSample(ray, toTextureRay(ray), min(t, interval.y)), uStepMm, uUnitDistanceMm);
    color = color * (1.0 - classified.a) + (classified.a > 0.0 ? classified.rgb / classified.a : vec3(0.0)) * classified.a;
    alpha += classified.a;
  }
  return vec4(color, clamp(alpha, 0.0, 1.0));
}
#endif

layout(local_size_x = 8, local_size_y = 8) in;

void main() {
  ivec2 pixel = uTileOrigin + ivec2(gl_GlobalInvocationID.xy);
  if (all(lessThan(pixel, uSize))) {
    Ray ray = pixelRay(vec2(pixel) + 0.5);
    FragmentCursor fragment = uOpaqueSurfaces ? singleFragment(imageLoad(uSurfaces, pixel).xy)
                                              : beginList(uUseLists ? imageLoad(uHeads, pixel).r : kEndOfList);
    // A long list was sorted in place: its head goes back to the heads image, so that the lists
    // stay whole for the next frame that resolves them again (reuseUnchangedLists).
    if (fragment.linked) imageStore(uHeads, pixel, uvec4(fragment.head));
    atomicMax(maxListLength, fragment.length);
    atomicAdd(nonEmptyPixels, fragment.length > 0u ? 1u : 0u);
    atomicAdd(pixelsPastLayerLimit, fragment.length > kLayerLimit ? 1u : 0u);
    vec3 color = uBackground;
    if (uMode == kModeDepthComplexity) {
      imageStore(uCounts, pixel, uvec4(fragment.length));
    } else if (uMode == kModeMaximumIntensity) {
      color = maximumIntensity(ray);
    } else {
      float jitter = uJitter ? jitterOffset(uint(pixel.x), uint(pixel.y), uJitterSeed) : 0.0;
#ifdef PAPER_VARIANT
      vec4 accumulated = paperComposite(ray, jitter, fragment);
#else
      vec4 accumulated = composite(ray, jitter, fragment);
#endif
      color = accumulated.rgb + (1.0 - accumulated.a) * uBackground;
    }
    imageStore(uOutput, pixel, vec4(color, 1.0));
  }
}
