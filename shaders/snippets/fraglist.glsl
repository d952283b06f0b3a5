// Reading one pixel's fragment list in depth order. A list of up to LOCAL_CAPACITY nodes is
// insertion-sorted into local arrays in one walk. A longer one is merge-sorted in place in the
// node buffer (bottom-up, O(n log n) node visits) and then followed link by link: llvmpipe stops
// any loop after 65 535 iterations, which quadratic schemes reached at a few hundred layers.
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
  uint length;  // nodes in the list
  bool linked;  // a long list, sorted in place: follow `node`
  uint head;    // the list's first node after sorting (a long list's head changes)
  uint node;
  uint slot;    // a short list: the next entry of the local arrays
  bool valid;   // depth and color hold the current fragment
  float depth;
  uint color;
};

bool keyLess(float depthA, uint colorA, uint nodeA, float depthB, uint colorB, uint nodeB) {
  return depthA < depthB || (depthA == depthB && (colorA < colorB || (colorA == colorB && nodeA < nodeB)));
}

// True when node a (with its data) sorts before node b.
bool nodeLess(uint a, uvec3 dataA, uint b, uvec3 dataB) {
  return keyLess(uintBitsToFloat(dataA.y), dataA.x, a, uintBitsToFloat(dataB.y), dataB.x, b);
}

// Bottom-up merge sort of a linked list in place (after S. Tatham's list merge sort); returns
// the new head. Every pass walks the list once, so n nodes cost about n log2 n visits.
uint sortLinkedList(uint head, uint length) {
  uint list = head;
  for (uint width = 1u; width < length; width *= 2u) {
    uint p = list;
    uint tail = kEndOfList;
    list = kEndOfList;
    while (p != kEndOfList) {
      uint q = p;
      uint pSize = 0u;
      for (uint i = 0u; i < width && q != kEndOfList; ++i) {
        pSize++;
        q = loadNode(q).z;
      }
      uint qSize = q != kEndOfList ? width : 0u;
      uvec3 pData = loadNode(p);
      uvec3 qData = q != kEndOfList ? loadNode(q) : uvec3(0u);
      while (pSize > 0u || qSize > 0u) {
        bool takeP = qSize == 0u || (pSize > 0u && !nodeLess(q, qData, p, pData));
        uint taken = takeP ? p : q;
        if (takeP) {
          p = pData.z;
          pSize--;
          if (pSize > 0u) pData = loadNode(p);
        } else {
          q = qData.z;
          qSize = q != kEndOfList ? qSize - 1u : 0u;
          if (qSize > 0u) qData = loadNode(q);
        }
        if (tail != kEndOfList) storeNext(tail, taken);
        else list = taken;
        tail = taken;
      }
      p = q;
    }
    storeNext(tail, kEndOfList);
  }
  return list;
}

// Insertion-sorts a short list (at most LOCAL_CAPACITY nodes) into the local arrays.
void sortIntoLocalArrays(uint head) {
  int count = 0;
  for (uint node = head; node != kEndOfList;) {
    uvec3 data = loadNode(node);
    float depth = uintBitsToFloat(data.y);
    int slot = count;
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
    count++;
    node = data.z;
  }
}

// Moves to the next fragment; cursor.valid is false past the last.
void advance(inout FragmentCursor cursor) {
  if (cursor.linked) {
    cursor.valid = cursor.node != kEndOfList;
    if (cursor.valid) {
      uvec3 data = loadNode(cursor.node);
      cursor.depth = uintBitsToFloat(data.y);
      cursor.color = data.x;
      cursor.node = data.z;
    }
  } else {
    cursor.valid = cursor.slot < cursor.length;
    if (cursor.valid) {
      cursor.depth = localDepth[cursor.slot];
      cursor.color = localColor[cursor.slot];
      cursor.slot++;
    }
  }
}

vec4 cursorColor(FragmentCursor cursor) { return unpackUnorm4x8(cursor.color); }

// Counts and sorts the list, and moves to its first fragment.
FragmentCursor beginList(uint head) {
  FragmentCursor cursor;
  cursor.length = 0u;
  for (uint node = head; node != kEndOfList; node = loadNode(node).z) cursor.length++;
  cursor.linked = cursor.length > uint(LOCAL_CAPACITY);
  cursor.node = cursor.linked ? sortLinkedList(head, cursor.length) : kEndOfList;
  cursor.head = cursor.linked ? cursor.node : head;
  if (!cursor.linked) sortIntoLocalArrays(head);
  cursor.slot = 0u;
  cursor.valid = false;
  cursor.depth = 0.0;
  cursor.color = 0u;
  advance(cursor);
  return cursor;
}

// The one fragment of an opaque-surfaces frame (colour, t as bits); t = +inf: none.
FragmentCursor singleFragment(uvec2 surface) {
  FragmentCursor cursor = beginList(kEndOfList);
  float depth = uintBitsToFloat(surface.y);
  if (!isinf(depth)) {
    cursor.length = 1u;
    cursor.valid = true;
    cursor.depth = depth;
    cursor.color = surface.x;
    cursor.slot = 1u;
  }
  return cursor;
}
#endif
