// The ray through a pixel centre, from the near plane, with unit direction: its parameter t is
// the depth both passes use, in millimetres. CPU twin: core/reference/PixelRay.cpp.
#ifndef DIAPHANE_RAY_GLSL
#define DIAPHANE_RAY_GLSL

uniform mat4 uInverseViewProjection;
uniform vec2 uViewport;

struct Ray {
  vec3 origin;
  vec3 direction;
  float farT;
};

Ray pixelRay(vec2 pixelCentre) {
  vec2 ndc = pixelCentre / uViewport * 2.0 - 1.0;
  vec4 nearPoint = uInverseViewProjection * vec4(ndc, -1.0, 1.0);
  vec4 farPoint = uInverseViewProjection * vec4(ndc, 1.0, 1.0);
  Ray ray;
  ray.origin = nearPoint.xyz / nearPoint.w;
  vec3 toFar = farPoint.xyz / farPoint.w - ray.origin;
  ray.farT = length(toFar);
  ray.direction = toFar / ray.farT;
  return ray;
}

// Slab test against [low, high] in a frame reached by an affine map (which keeps t).
vec2 intersectBox(vec3 origin, vec3 direction, vec3 low, vec3 high) {
  vec3 inverse = 1.0 / direction;
  vec3 a = (low - origin) * inverse;
  vec3 b = (high - origin) * inverse;
  vec3 nearest = min(a, b);
  vec3 farthest = max(a, b);
  return vec2(max(max(nearest.x, nearest.y), nearest.z), min(min(farthest.x, farthest.y), farthest.z));
}

#endif
