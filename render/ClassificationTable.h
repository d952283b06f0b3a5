#pragma once
// The volume's classification on the GPU: the table of core/reference/ClassificationLut
// (windowing, transfer function and colour adjustment as functions of HU) as an RGBA32F 1D
// texture, with the uniforms that read it (snippets/classification.glsl). It is built again
// only when the parts of the visual state it depends on change, and each build classifies the
// scene's bricks for empty-space skipping. With pre-integration on, it also holds the tables of
// core/reference/PreintegrationTable (snippets/preintegration.glsl) as an RGBA32F 2D texture,
// built again when the classification or the step changes.
#include <QOpenGLFunctions_4_5_Core>
#include <cstdint>
#include <optional>

#include "model/VisualState.h"
#include "render/GlObject.h"

namespace diaphane::reference {
class ClassificationLut;
}

namespace diaphane::render {

class GpuScene;
class ShaderProgram;

class ClassificationTable {
 public:
  // What the pre-integration tables are built for.
  struct Preintegration {
    bool enabled = false;
    double stepMm = 1.0;
    bool operator==(const Preintegration&) const = default;
  };

  explicit ClassificationTable(QOpenGLFunctions_4_5_Core& gl);

  // Builds the table for `state` (and the pre-integration tables when enabled) unless the last
  // one was built from the same classification and pre-integration.
  void update(const VisualState& state, GpuScene& scene, const Preintegration& preintegration);
  // A new case: the next update builds the table (and classifies the new bricks) again.
  void forget() { builtFrom_.reset(); }

  // The table's uniforms; the table must have been built.
  void applyTo(ShaderProgram& program) const;
  [[nodiscard]] GLuint texture() const { return texture_.id(); }
  // 0 unless pre-integration tables are built.
  [[nodiscard]] GLuint preintegrationTexture() const { return preintegrationTexture_.id(); }
  // Wall time of the last pre-integration build on the CPU (0 without one).
  [[nodiscard]] double preintegrationBuildMs() const { return preintegrationBuildMs_; }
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
    float preintegrationFirstHu = 0.0F;
    float preintegrationLastHu = 0.0F;
    float preintegrationCellHu = 1.0F;
    int preintegrationCells = 1;
    float preintegrationStepMm = 1.0F;
  };

  // Uploads the pre-integration tables and returns the HU margin the bricks need.
  double buildPreintegration(const reference::ClassificationLut& table, double stepMm);

  QOpenGLFunctions_4_5_Core& gl_;
  GlTexture texture_;
  GlTexture preintegrationTexture_;
  Uniforms uniforms_;
  double preintegrationBuildMs_ = 0.0;
  std::uint64_t bytes_ = 0;
  bool transparent_ = false;
  std::optional<VisualState> builtFrom_;
  Preintegration preintegrationFrom_;
};

}  // namespace diaphane::render
