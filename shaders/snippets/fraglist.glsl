// Reading one pixel's fragment list in depth order. Lists up to LOCAL_CAPACITY nodes are copied
// into local arrays and insertion-sorted; longer ones are walked in order straight from the node
// buffer, each step picking the smallest key above the last one (quadratic, but exact and rare).
// The key is (depth, colour bits), so fragments at equal depth are taken in an order that does
// not depend on the order the rasteriser produced them, and the image stays bit-identical when
// the draw order changes.
#ifndef DIAPHANE_FRAGLIST_GLSL
#define DIAPHANE_FRAGLIST_GLSL
#include "nodes.glsl"

#ifndef LOCAL_CAPACITY
#define LOCAL_CAPACITY 64
#endif

float localDepth[LOCAL_CAPACITY];
uint localColor[LOCAL_CAPACITY];
uint listHead;
uint listLength;
uint cursor;         // local path: next index
float keyDepth;      // long path: the current key
uint keyColor;
uint duplicatesLeft; // long path: more nodes with exactly the current key

bool hasNext;
float nextDepth;
vec4 nextColor;

bool keyLess(float depthA, uint colorA, float depthB, uint colorB) {
  return depthA < depthB || (depthA == depthB && colorA < colorB);
}

void advanceLong() {
  if (duplicatesLeft > 0u) {
    duplicatesLeft--;
    return;  // the same key again
  }
  bool found = false;
  float bestDepth = 0.0;
  uint bestColor = 0u;
  uint copies = 0u;
  for (uint node = listHead; node != kEndOfList;) {
    uvec3 data = loadNode(node);
    float depth = uintBitsToFloat(data.y);
    if ((!hasNext && cursor == 0u) || keyLess(keyDepth, keyColor, depth, data.x)) {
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
  cursor = 1u;  // marks that a first key was taken
  hasNext = found;
  if (!found) return;
  keyDepth = bestDepth;
  keyColor = bestColor;
  duplicatesLeft = copies - 1u;
  nextDepth = bestDepth;
  nextColor = unpackUnorm4x8(bestColor);
}

void advance() {
  if (listLength > uint(LOCAL_CAPACITY)) {
    advanceLong();
    return;
  }
  hasNext = cursor < listLength;
  if (!hasNext) return;
  nextDepth = localDepth[cursor];
  nextColor = unpackUnorm4x8(localColor[cursor]);
  cursor++;
}

void beginList(uint head) {
  listHead = head;
  listLength = 0u;
  for (uint node = head; node != kEndOfList;) {
    uvec3 data = loadNode(node);
    if (listLength < uint(LOCAL_CAPACITY)) {
      // Insertion sort while gathering.
      float depth = uintBitsToFloat(data.y);
      int slot = int(listLength);
      while (slot > 0 && keyLess(depth, data.x, localDepth[slot - 1], localColor[slot - 1])) {
        localDepth[slot] = localDepth[slot - 1];
        localColor[slot] = localColor[slot - 1];
        slot--;
      }
      localDepth[slot] = depth;
      localColor[slot] = data.x;
    }
    listLength++;
    node = data.z;
  }
  cursor = 0u;
  hasNext = false;
  duplicatesLeft = 0u;
  advance();
}

#endif
