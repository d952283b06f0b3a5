#include "render/ClassificationTable.h"

#include <algorithm>

#include "reference/ClassificationLut.h"
#include "reference/PreintegrationTable.h"
#include "render/GpuScene.h"
#include "render/ShaderProgram.h"
#include "util/Stopwatch.h"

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

void ClassificationTable::update(const VisualState& state, GpuScene& scene,
                                 const Preintegration& preintegration) {
  if (builtFrom_ && sameClassification(*builtFrom_, state) &&
      preintegrationFrom_ == preintegration) {
    return;
  }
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
  uniforms_ = Uniforms{static_cast<float>(table.firstHu()), static_cast<float>(table.spacingHu()),
                       entries, table.purpose() == reference::LutPurpose::MaximumIntensity,
                       static_cast<float>(table.unitDistanceMm())};
  const bool preintegrate = preintegration.enabled && purpose == reference::LutPurpose::Compositing;
  const double marginHu = preintegrate ? buildPreintegration(table, preintegration.stepMm) : 0.0;
  if (!preintegrate) {
    preintegrationTexture_ = GlTexture{};
    preintegrationBuildMs_ = 0.0;
  }
  scene.classifyBricks(table, marginHu);
  builtFrom_ = state;
  preintegrationFrom_ = preintegration;
}

double ClassificationTable::buildPreintegration(const reference::ClassificationLut& table,
                                                double stepMm) {
  const Stopwatch build;
  const reference::PreintegrationTable preintegrated(table, stepMm);
  preintegrationBuildMs_ = build.elapsedMs();
  const int width = preintegrated.nodes();
  const int height = width * reference::PreintegrationTable::kLengths;
  preintegrationTexture_ = GlTexture::create(gl_, GL_TEXTURE_2D);
  gl_.glTextureStorage2D(preintegrationTexture_.id(), 1, GL_RGBA32F, width, height);
  gl_.glTextureSubImage2D(preintegrationTexture_.id(), 0, 0, 0, width, height, GL_RGBA, GL_FLOAT,
                          preintegrated.entries().data());
  bytes_ += static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height) * 16U;
  uniforms_.preintegrationFirstHu = static_cast<float>(preintegrated.firstHu());
  uniforms_.preintegrationLastHu = static_cast<float>(table.lastHu());
  uniforms_.preintegrationCellHu = static_cast<float>(preintegrated.cellHu());
  uniforms_.preintegrationCells = preintegrated.cells();
  uniforms_.preintegrationStepMm = static_cast<float>(stepMm);
  return preintegrated.cellHu();
}

void ClassificationTable::applyTo(ShaderProgram& program) const {
  program.set("uLutFirstHu", uniforms_.firstHu);
  program.set("uLutSpacingHu", uniforms_.spacingHu);
  program.set("uLutEntries", uniforms_.entries);
  program.set("uLutClamps", uniforms_.clamps);
  program.set("uUnitDistanceMm", uniforms_.unitDistanceMm);
  program.set("uPreintegrationFirstHu", uniforms_.preintegrationFirstHu);
  program.set("uPreintegrationLastHu", uniforms_.preintegrationLastHu);
  program.set("uPreintegrationCellHu", uniforms_.preintegrationCellHu);
  program.set("uPreintegrationCells", uniforms_.preintegrationCells);
  program.set("uPreintegrationStepMm", uniforms_.preintegrationStepMm);
}

}  // namespace diaphane::render
