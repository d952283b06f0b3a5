// Reading one pixel's fragment list in depth order. Lists up to LOCAL_CAPACITY nodes are copied
// into local arrays and insertion-sorted; longer ones are walked in order straight from the node
// buffer, each step picking the smallest key above the last one (quadratic, but exact and rare).
// The key is (depth, colour bits), so fragments at equal depth are taken in an order that does
// not depend on the order the rasteriser produced them, and the image stays bit-identical when
// the draw order changes. The walk's state lives in a FragmentCursor passed by inout.
#ifndef DIAPHANE_FRAGLIST_GLSL
#define DIAPHANE_FRAGLIST_GLSL
#include "nodes.glsl"

#ifndef LOCAL_CAPACITY
#define LOCAL_CAPACITY 64
#endif

float localDepth[LOCAL_CAPACITY];
uint localColor[LOCAL_CAPACITY];

struct FragmentCursor {
  uint head;
  uint length;
  uint index;           // fragments taken so far
  uint duplicatesLeft;  // long path: more nodes with exactly the current key
  bool valid;           // depth and color hold the next fragment
  float depth;
  uint color;
};

bool keyLess(float depthA, uint colorA, float depthB, uint colorB) {
  return depthA < depthB || (depthA == depthB && colorA < colorB);
}

// Long lists: the smallest key above the current one, with its multiplicity.
void scanForNextKey(inout FragmentCursor cursor) {
  bool first = cursor.index == 0u;
  float keyDepth = cursor.depth;
  uint keyColor = cursor.color;
  bool found = false;
  float bestDepth = 0.0;
  uint bestColor = 0u;
  uint copies = 0u;
  for (uint node = cursor.head; node != kEndOfList;) {
    uvec3 data = loadNode(node);
    float depth = uintBitsToFloat(data.y);
    if (first || keyLess(keyDepth, keyColor, depth, data.x)) {
      if (!found || keyLess(depth, data.x, bestDepth, bestColor)) {
        found = true;
        bestDepth = depth;
        bestColor = data.x;
        copies = 1u;
      } else if (depth == bestDepth && data.x == bestColor) {
        copies++;
      }
    }
    node = data.z;
  }
  cursor.valid = found;
  cursor.index++;
  if (found) {
    cursor.depth = bestDepth;
    cursor.color = bestColor;
    cursor.duplicatesLeft = copies - 1u;
  }
}

void advanceLong(inout FragmentCursor cursor) {
  if (cursor.duplicatesLeft > 0u) {
    cursor.duplicatesLeft--;
    cursor.index++;
  } else {
    scanForNextKey(cursor);
  }
}

// Moves to the next fragment; cursor.valid is false past the last.
void advance(inout FragmentCursor cursor) {
  if (cursor.length > uint(LOCAL_CAPACITY)) {
    advanceLong(cursor);
  } else {
    cursor.valid = cursor.index < cursor.length;
    if (cursor.valid) {
      cursor.depth = localDepth[cursor.index];
      cursor.color = localColor[cursor.index];
      cursor.index++;
    }
  }
}

vec4 cursorColor(FragmentCursor cursor) { return unpackUnorm4x8(cursor.color); }

// Gathers (and for short lists sorts) the list, and moves to its first fragment.
FragmentCursor beginList(uint head) {
  uint length = 0u;
  for (uint node = head; node != kEndOfList;) {
    uvec3 data = loadNode(node);
    if (length < uint(LOCAL_CAPACITY)) {
      float depth = uintBitsToFloat(data.y);
      int slot = int(length);
      while (slot > 0 && keyLess(depth, data.x, localDepth[slot - 1], localColor[slot - 1])) {
        localDepth[slot] = localDepth[slot - 1];
        localColor[slot] = localColor[slot - 1];
        slot--;
      }
      localDepth[slot] = depth;
      localColor[slot] = data.x;
    }
    length++;
    node = data.z;
  }
  FragmentCursor cursor;
  cursor.head = head;
  cursor.length = length;
  cursor.index = 0u;
  cursor.duplicatesLeft = 0u;
  cursor.valid = false;
  cursor.depth = 0.0;
  cursor.color = 0u;
  advance(cursor);
  return cursor;
}

#endif
