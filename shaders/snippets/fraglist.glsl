// Reading one pixel's fragment list in depth order, LOCAL_CAPACITY fragments at a time: each
// refill walks the list once and keeps, insertion-sorted in local arrays, the LOCAL_CAPACITY
// smallest keys above the last fragment taken. A short list takes one walk; a list of n nodes
// takes ceil(n / LOCAL_CAPACITY). (Picking one key per walk, n walks of n nodes, lost the deepest
// fragments of a 300-node list on llvmpipe, which stops a loop after 65 535 iterations.)
//
// The key is (depth, colour bits, node index), unique, so fragments at equal depth are taken in
// an order that does not depend on the order the rasteriser produced them: the image stays
// bit-identical when the draw order changes (nodes with equal depth and colour are identical, so
// their index order cannot change the image). The state lives in a FragmentCursor.
#ifndef DIAPHANE_FRAGLIST_GLSL
#define DIAPHANE_FRAGLIST_GLSL
#include "nodes.glsl"

#ifndef LOCAL_CAPACITY
#define LOCAL_CAPACITY 64
#endif

float localDepth[LOCAL_CAPACITY];
uint localColor[LOCAL_CAPACITY];
uint localNode[LOCAL_CAPACITY];

struct FragmentCursor {
  uint head;
  uint length;     // nodes in the list
  uint filled;     // sorted entries in the local arrays
  uint slot;       // the next entry to take
  bool exhausted;  // the last refill held everything that was left
  bool started;    // a fragment was taken: last* hold its key
  float lastDepth;
  uint lastColor;
  uint lastNode;
  bool valid;      // depth and color hold the current fragment
  float depth;
  uint color;
};

bool keyLess(float depthA, uint colorA, uint nodeA, float depthB, uint colorB, uint nodeB) {
  return depthA < depthB || (depthA == depthB && (colorA < colorB || (colorA == colorB && nodeA < nodeB)));
}

// Fills the local arrays with the smallest keys above the last one taken; returns how many
// nodes lay above it.
uint refill(inout FragmentCursor cursor) {
  const uint last = uint(LOCAL_CAPACITY - 1);
  uint filled = 0u;
  uint above = 0u;
  for (uint node = cursor.head; node != kEndOfList;) {
    uvec3 data = loadNode(node);
    float depth = uintBitsToFloat(data.y);
    bool pending = !cursor.started ||
                   keyLess(cursor.lastDepth, cursor.lastColor, cursor.lastNode, depth, data.x, node);
    if (pending) {
      above++;
      bool fits = filled < uint(LOCAL_CAPACITY) ||
                  keyLess(depth, data.x, node, localDepth[last], localColor[last], localNode[last]);
      if (fits) {
        int slot = int(min(filled, last));  // when full, the largest key makes way
        while (slot > 0 && keyLess(depth, data.x, node, localDepth[slot - 1], localColor[slot - 1],
                                   localNode[slot - 1])) {
          localDepth[slot] = localDepth[slot - 1];
          localColor[slot] = localColor[slot - 1];
          localNode[slot] = localNode[slot - 1];
          slot--;
        }
        localDepth[slot] = depth;
        localColor[slot] = data.x;
        localNode[slot] = node;
        filled = min(filled + 1u, uint(LOCAL_CAPACITY));
      }
    }
    node = data.z;
  }
  cursor.filled = filled;
  cursor.slot = 0u;
  cursor.exhausted = above <= uint(LOCAL_CAPACITY);
  return above;
}

// Moves to the next fragment; cursor.valid is false past the last.
void advance(inout FragmentCursor cursor) {
  if (cursor.slot >= cursor.filled && !cursor.exhausted) refill(cursor);
  cursor.valid = cursor.slot < cursor.filled;
  if (cursor.valid) {
    cursor.depth = localDepth[cursor.slot];
    cursor.color = localColor[cursor.slot];
    cursor.lastDepth = cursor.depth;
    cursor.lastColor = cursor.color;
    cursor.lastNode = localNode[cursor.slot];
    cursor.started = true;
    cursor.slot++;
  }
}

vec4 cursorColor(FragmentCursor cursor) { return unpackUnorm4x8(cursor.color); }

// Counts the list, sorts its first LOCAL_CAPACITY fragments, and moves to the first.
FragmentCursor beginList(uint head) {
  FragmentCursor cursor;
  cursor.head = head;
  cursor.started = false;
  cursor.lastDepth = 0.0;
  cursor.lastColor = 0u;
  cursor.lastNode = 0u;
  cursor.valid = false;
  cursor.depth = 0.0;
  cursor.color = 0u;
  cursor.length = refill(cursor);
  advance(cursor);
  return cursor;
}

#endif
