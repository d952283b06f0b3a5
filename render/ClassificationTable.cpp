#include "render/ClassificationTable.h"

#include <algorithm>

#include "reference/ClassificationLut.h"
#include "render/GpuScene.h"
#include "render/ShaderProgram.h"

namespace diaphane::render {
namespace {

bool isMaximumIntensity(const VisualState& state) {
  return state.renderMode == RenderMode::MaximumIntensity;
}

// The table depends on these parts of the state only.
bool sameClassification(const VisualState& a, const VisualState& b) {
  return a.windowing == b.windowing && a.transferFunction == b.transferFunction &&
         a.colorAdjustment == b.colorAdjustment && isMaximumIntensity(a) == isMaximumIntensity(b);
}

}  // namespace

ClassificationTable::ClassificationTable(QOpenGLFunctions_4_5_Core& gl)
    : gl_(gl), texture_(GlTexture::create(gl, GL_TEXTURE_1D)) {}

void ClassificationTable::update(const VisualState& state, GpuScene& scene) {
  if (builtFrom_ && sameClassification(*builtFrom_, state)) return;
  GLint maxTextureSize = 0;
  gl_.glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTextureSize);
  const auto purpose = isMaximumIntensity(state) ? reference::LutPurpose::MaximumIntensity
                                                 : reference::LutPurpose::Compositing;
  const reference::ClassificationLut table(
      state, purpose, std::min(maxTextureSize, reference::ClassificationLut::kDefaultMaxEntries));
  const int entries = table.entryCount();
  texture_ =
      GlTexture::create(gl_, GL_TEXTURE_1D);  // immutable storage: a new size needs a new texture
  gl_.glTextureStorage1D(texture_.id(), 1, GL_RGBA32F, entries);
  gl_.glTextureSubImage1D(texture_.id(), 0, 0, entries, GL_RGBA, GL_FLOAT, table.entries().data());
  bytes_ = static_cast<std::uint64_t>(entries) * 16U;
  transparent_ = table.transparentEverywhere();
  scene.classifyBricks(table);
  uniforms_ = Uniforms{static_cast<float>(table.firstHu()), static_cast<float>(table.spacingHu()),
                       entries, table.purpose() == reference::LutPurpose::MaximumIntensity,
                       static_cast<float>(table.unitDistanceMm())};
  builtFrom_ = state;
}

void ClassificationTable::applyTo(ShaderProgram& program) const {
  program.set("uLutFirstHu", uniforms_.firstHu);
  program.set("uLutSpacingHu", uniforms_.spacingHu);
  program.set("uLutEntries", uniforms_.entries);
  program.set("uLutClamps", uniforms_.clamps);
  program.set("uUnitDistanceMm", uniforms_.unitDistanceMm);
}

}  // namespace diaphane::render
