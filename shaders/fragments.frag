// Pass 1: append every fragment of the drawn segments to its pixel's linked list. The counter
// keeps counting past the capacity, so the renderer learns the exact size to grow to.
// With OPAQUE_SURFACES (every drawn segment opaque), the nearest fragment per pixel is kept by
// the depth test instead, as (colour, t) in an RG32UI target, and no list is built.
layout(early_fragment_tests) in;
#include "ray.glsl"
#include "roi.glsl"
#include "shading.glsl"
#include "nodes.glsl"

in vec3 vPatient;
in vec3 vNormal;
uniform vec4 uColor;  // sRGB colour and opacity of the segment
uniform bool uClipMeshes;
uniform uint uCapacity;
layout(r32ui, binding = IMAGE_HEADS) uniform uimage2D uHeads;
// The node counter is a plain SSBO word with atomicAdd: llvmpipe's atomic_uint counters make
// the list pass 4x slower.
layout(std430, binding = SSBO_NODE_COUNTER) buffer NodeCounter { uint nodeCounter; };

#ifdef OPAQUE_SURFACES
layout(location = 0) out uvec2 oSurface;
#endif

void main() {
  if (uClipMeshes && !insideRoi(vPatient)) discard;
  Ray ray = pixelRay(gl_FragCoord.xy);
  float t = dot(vPatient - ray.origin, ray.direction);
  vec4 shaded = shadeSurface(uColor.rgb, uColor.a, vNormal, -ray.direction);
#ifdef OPAQUE_SURFACES
  oSurface = uvec2(packColor(shaded), floatBitsToUint(t));
  return;
#endif
  uint index = atomicAdd(nodeCounter, 1u);
  if (index < uCapacity) {
    uint previous = imageAtomicExchange(uHeads, ivec2(gl_FragCoord.xy), index);
    storeNode(index, uvec3(packColor(shaded), floatBitsToUint(t), previous));
  }
}
