#pragma once
// The CPU reference renderer: the accuracy oracle for the GL renderer. It renders the same scene
// (Case + VisualState + any camera) by casting a double-precision ray through every pixel
// centre, collecting every mesh crossing on it, and marching the volume front to back with each
// crossing composited exactly at its depth (the step it falls in is split there).
//
// Two uses, kept apart in the tests:
// - the fine oracle: a step of 1/8 voxel or less, no jitter, unquantised fragment colours;
// - the GPU's exact sampling: the same step, jitter seed and RGBA8 node colours as the shader,
//   to check the implementation rather than the discretisation.
// It never stops early. See docs/rendering.md for the sampling rules both renderers follow.
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <vector>

#include "model/Case.h"
#include "reference/ReferenceImage.h"

namespace diaphane::reference {

class TriangleBvh;

struct ReferenceSettings {
  double stepMm = 0.0;  // 0: fineStepMm of the volume
  bool jitter = false;  // the GPU jitters; the fine oracle does not need to
  std::uint32_t jitterSeed = 0;
  bool quantizeFragments = false;  // round fragment colours to RGBA8, as the node buffer does
  // Pre-integrated classification (PreintegrationTable) instead of the midpoint rule: each
  // piece from the HU at its two ends, as RendererSettings::preintegrated does on the GPU.
  bool preintegrated = false;
  int preintegrationCells = 0;  // 0: PreintegrationTable::kDefaultCells
  unsigned threads = 0;         // 0: all cores
};

class ReferenceRenderer {
 public:
  explicit ReferenceRenderer(const Case& shownCase);
  ~ReferenceRenderer();
  ReferenceRenderer(const ReferenceRenderer&) = delete;
  ReferenceRenderer& operator=(const ReferenceRenderer&) = delete;

  [[nodiscard]] ReferenceImage render(const VisualState& state, const glm::dmat4& view,
                                      const glm::dmat4& projection, glm::ivec2 size,
                                      const ReferenceSettings& settings) const;

  // The colours of some pixels only (x, y from the bottom-left), as render() would give them,
  // for large images where the whole reference would take too long: a random subset of pixels
  // estimates the error. Not for the depth-complexity mode, whose colours depend on every pixel.
  [[nodiscard]] std::vector<glm::dvec3> renderPixels(const VisualState& state,
                                                     const glm::dmat4& view,
                                                     const glm::dmat4& projection, glm::ivec2 size,
                                                     const ReferenceSettings& settings,
                                                     const std::vector<glm::ivec2>& pixels) const;

  // 1/8 of the smallest voxel spacing (1/8 mm without a volume).
  [[nodiscard]] static double fineStepMm(const Volume* volume);
  // The GL renderer's default step: half the smallest voxel spacing.
  [[nodiscard]] static double defaultStepMm(const Volume* volume);

 private:
  class PixelTracer;

  const Case& case_;
  std::unique_ptr<TriangleBvh> bvh_;
};

}  // namespace diaphane::reference
