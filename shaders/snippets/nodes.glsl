// The per-pixel linked lists. Heads: an r32ui image holding the newest node of each pixel
// (kEndOfList when empty). Nodes: 12 bytes each, as three uints
//   [0] colour, premultiplied RGBA8 (packColor: r in the low byte)
//   [1] depth, the ray parameter t in millimetres (floatBitsToUint)
//   [2] next node, or kEndOfList
// spread over up to four SSBO bindings, because one binding holds at most
// GL_MAX_SHADER_STORAGE_BLOCK_SIZE bytes (128 MiB on llvmpipe). GLSL cannot index an array of
// buffer blocks with a non-uniform value, so the chunk is picked by branching.
#ifndef DIAPHANE_NODES_GLSL
#define DIAPHANE_NODES_GLSL

const uint kEndOfList = 0xFFFFFFFFu;

// RGBA8 with ties rounded up, like core/reference/Compositing::quantize8. packUnorm4x8 leaves the
// rounding of ties to the implementation (llvmpipe rounds them to even), and ties are common:
// an opacity of 0.3 or 0.5 gives an alpha of exactly 76.5 or 127.5 in float.
uint packColor(vec4 color) {
  uvec4 bytes = uvec4(floor(clamp(color, 0.0, 1.0) * 255.0 + 0.5));
  return bytes.r | (bytes.g << 8u) | (bytes.b << 16u) | (bytes.a << 24u);
}

// Each pixel's nodes are touched by one invocation at a time (the list pass appends, the resolve
// may re-link a long list in place), so no memory qualifier is needed.

layout(std430, binding = SSBO_NODE_CHUNK_0) buffer Nodes0 { uint nodes0[]; };
layout(std430, binding = SSBO_NODE_CHUNK_1) buffer Nodes1 { uint nodes1[]; };
layout(std430, binding = SSBO_NODE_CHUNK_2) buffer Nodes2 { uint nodes2[]; };
layout(std430, binding = SSBO_NODE_CHUNK_3) buffer Nodes3 { uint nodes3[]; };
uniform uint uNodesPerChunk;

uvec3 loadNode(uint index) {
  uint chunk = index / uNodesPerChunk;
  uint base = (index - chunk * uNodesPerChunk) * 3u;
  uvec3 node;
  if (chunk == 0u) node = uvec3(nodes0[base], nodes0[base + 1u], nodes0[base + 2u]);
  else if (chunk == 1u) node = uvec3(nodes1[base], nodes1[base + 1u], nodes1[base + 2u]);
  else if (chunk == 2u) node = uvec3(nodes2[base], nodes2[base + 1u], nodes2[base + 2u]);
  else node = uvec3(nodes3[base], nodes3[base + 1u], nodes3[base + 2u]);
  return node;
}

void storeNode(uint index, uvec3 node) {
  uint chunk = index / uNodesPerChunk;
  uint base = (index - chunk * uNodesPerChunk) * 3u;
  if (chunk == 0u) { nodes0[base] = node.x; nodes0[base + 1u] = node.y; nodes0[base + 2u] = node.z; }
  else if (chunk == 1u) { nodes1[base] = node.x; nodes1[base + 1u] = node.y; nodes1[base + 2u] = node.z; }
  else if (chunk == 2u) { nodes2[base] = node.x; nodes2[base + 1u] = node.y; nodes2[base + 2u] = node.z; }
  else { nodes3[base] = node.x; nodes3[base + 1u] = node.y; nodes3[base + 2u] = node.z; }
}

// Re-links a node (the resolve's in-place sort of long lists).
void storeNext(uint index, uint next) {
  uint chunk = index / uNodesPerChunk;
  uint base = (index - chunk * uNodesPerChunk) * 3u + 2u;
  if (chunk == 0u) nodes0[base] = next;
  else if (chunk == 1u) nodes1[base] = next;
  else if (chunk == 2u) nodes2[base] = next;
  else nodes3[base] = next;
}

#endif
