#pragma once
// "Frame time scales with the occupied part of the volume, not with its bounding box" (issue 6),
// measured: one generated 256^3 volume at 1 mm whose HU is ten times the distance from its
// centre, so a transfer function visible below H HU shows a ball of radius H / 10 mm and leaves
// the rest empty. Each threshold is timed with empty-space skipping on and off, all interleaved
// in one run (the same case and camera), and printed as a markdown table with the share of
// occupied voxels and of sampled bricks.
#include <glm/glm.hpp>

namespace diaphane::bench {

class OccupancyScaling {
 public:
  OccupancyScaling(glm::ivec2 size, int warmup, int frames)
      : size_(size), warmup_(warmup), frames_(frames) {}
  void run() const;

 private:
  glm::ivec2 size_;
  int warmup_;
  int frames_;
};

}  // namespace diaphane::bench
