#pragma once
// The volume's classification on the GPU: the table of core/reference/ClassificationLut
// (windowing, transfer function and colour adjustment as functions of HU) as an RGBA32F 1D
// texture, with the uniforms that read it (snippets/classification.glsl). It is built again
// only when the parts of the visual state it depends on change, and each build classifies the
// scene's bricks for empty-space skipping.
#include <QOpenGLFunctions_4_5_Core>
#include <cstdint>
#include <optional>

#include "model/VisualState.h"
#include "render/GlObject.h"

namespace diaphane::render {

class GpuScene;
class ShaderProgram;

class ClassificationTable {
 public:
  explicit ClassificationTable(QOpenGLFunctions_4_5_Core& gl);

  // Builds the table for `state` unless the last one was built from the same classification.
  void update(const VisualState& state, GpuScene& scene);
  // A new case: the next update builds the table (and classifies the new bricks) again.
  void forget() { builtFrom_.reset(); }

  // The table's uniforms; the table must have been built.
  void applyTo(ShaderProgram& program) const;
  [[nodiscard]] GLuint texture() const { return texture_.id(); }
  [[nodiscard]] std::uint64_t bytes() const { return bytes_; }
  // Every entry has alpha 0: outside the table a compositing sample is transparent too, so the
  // volume adds nothing anywhere.
  [[nodiscard]] bool transparentEverywhere() const { return transparent_; }

 private:
  struct Uniforms {
    float firstHu = 0.0F;
    float spacingHu = 1.0F;
    int entries = 0;
    bool clamps = false;
    float unitDistanceMm = 1.0F;
  };

  QOpenGLFunctions_4_5_Core& gl_;
  GlTexture texture_;
  Uniforms uniforms_;
  std::uint64_t bytes_ = 0;
  bool transparent_ = false;
  std::optional<VisualState> builtFrom_;
};

}  // namespace diaphane::render
