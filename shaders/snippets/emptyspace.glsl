// Empty-space skipping: which bricks of the volume cannot add anything under the current
// classification (core/reference/BrickValueRange, one R8UI texel per brick, 0 = transparent
// everywhere), and how far a ray may step over one. The march (resolve.comp) uses it so that
// the image stays bit-identical to sampling every step: a skipped step would have sampled an
// alpha of exactly 0, and steps holding a mesh fragment are never jumped over.
#ifndef DIAPHANE_EMPTYSPACE_GLSL
#define DIAPHANE_EMPTYSPACE_GLSL

#include "ray.glsl"

uniform bool uSkipEmpty;
uniform int uBrickSize;
// The index-space box of the bricks that may contribute (core/reference/OccupiedBrickBox), a
// little wider; uOccupiedEmpty when none may.
uniform bool uOccupiedEmpty;
uniform vec3 uOccupiedLow;
uniform vec3 uOccupiedHigh;
layout(binding = TEXTURE_BRICKS) uniform usampler3D uBricks;

// The ray in index space (voxel centres at integers); an affine map keeps the parameter t.
struct IndexRay {
  vec3 origin;
  vec3 direction;
};

// Whether the sample at t lies in a brick that classifies as transparent everywhere. Either way
// `brickEnd` is where the ray leaves that brick's box (for a ray parallel to a face, that axis
// never ends it), so that the march looks the next brick up only once it has left this one.
bool inEmptyBrick(IndexRay ray, float t, vec3 dimensions, out float brickEnd) {
  vec3 position = ray.origin + ray.direction * t;
  ivec3 brick = ivec3(clamp(position, vec3(0.0), dimensions - 1.0)) / uBrickSize;
  vec3 low = vec3(brick * uBrickSize);
  vec3 high = low + float(uBrickSize);
  vec3 face = mix(low, high, greaterThan(ray.direction, vec3(0.0)));
  bvec3 moving = greaterThan(abs(ray.direction), vec3(1e-12));
  vec3 exitT = mix(vec3(3.0e38), (face - ray.origin) / mix(vec3(1.0), ray.direction, moving), moving);
  brickEnd = min(min(exitT.x, exitT.y), exitT.z);
  return texelFetch(uBricks, brick, 0).r == 0u;
}

// The ray's interval inside the occupied box: a sample before its start or after its end lies
// in a brick that classifies as transparent. Both ends are past any t when no brick contributes.
vec2 occupiedInterval(IndexRay ray) {
  return uOccupiedEmpty ? vec2(3.0e38) : intersectBox(ray.origin, ray.direction, uOccupiedLow, uOccupiedHigh);
}

// inEmptyBrick, answered first by the occupied box: before the ray enters it, the march may
// step on to where it enters (`brickEnd`); after it has left, to the end of the ray.
bool emptyAt(IndexRay ray, float t, vec3 dimensions, vec2 occupied, out float brickEnd) {
  if (t < occupied.x) {
    brickEnd = occupied.x;
    return true;
  }
  if (t > occupied.y) {
    brickEnd = 3.0e38;
    return true;
  }
  return inEmptyBrick(ray, t, dimensions, brickEnd);
}

#endif
