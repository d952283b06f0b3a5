#pragma once
// The mesh level of detail on the error axis (issue 17): the case's frames at
// RendererSettings::meshDetailPixels of 0 (the full meshes) and more, all rendered in turn in
// one run, at the bench size and at half of it (where the view's interactive frames draw). Each
// row gives the triangles drawn, the list pass and the frame time, and the image's difference
// from the full-mesh frame of the same size. Printed as a markdown table.
#include <glm/glm.hpp>

namespace diaphane {
struct Case;
}

namespace diaphane::bench {

class GlFrameTimer;

class MeshDetailTable {
 public:
  MeshDetailTable(glm::ivec2 size, int warmup, int frames)
      : size_(size), warmup_(warmup), frames_(frames) {}
  // `shownCase` with its mesh levels built (MeshLevels), as `timer` was made from;
  // `levelsBuiltMs` the time that took.
  void run(GlFrameTimer& timer, const Case& shownCase, double levelsBuiltMs) const;

 private:
  glm::ivec2 size_;
  int warmup_;
  int frames_;
};

}  // namespace diaphane::bench
