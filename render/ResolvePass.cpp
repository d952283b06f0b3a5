#include "render/ResolvePass.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <string>
#include <vector>

#include "render/ClassificationTable.h"
#include "render/FrameTargets.h"
#include "render/GpuScene.h"
#include "render/NodeBuffer.h"
#include "render/PassTimestamps.h"
#include "render/RenderFrame.h"
#include "render/ResolveTiles.h"
#include "render/ShaderBindings.h"
#include "util/Stopwatch.h"

namespace diaphane::render {
namespace {

// How much wider than the occupied bricks the shader's box is (see setSceneUniforms).
constexpr double kOccupiedBoxMarginVoxels = 0.25;

// resolve.comp's modes.
constexpr int kModeComposite = 0;
constexpr int kModeMaximumIntensity = 1;
constexpr int kModeDepthComplexity = 2;

int shaderMode(RenderMode mode) {
  if (mode == RenderMode::MaximumIntensity) return kModeMaximumIntensity;
  if (mode == RenderMode::DepthComplexity) return kModeDepthComplexity;
  return kModeComposite;
}

}  // namespace

ResolvePass::ResolvePass(QOpenGLFunctions_4_5_Core& gl)
    : gl_(gl),
      heatProgram_(gl, "fullscreen.vert", "heatmap.frag"),
      listFigures_(GlBuffer::create(gl)),
      emptyVertexArray_(GlVertexArray::create(gl)) {
  gl_.glNamedBufferData(listFigures_.id(), sizeof(ListFigures), nullptr, GL_DYNAMIC_COPY);
  (void)program(Variant{});  // the usual variant, compiled up front
}

ShaderProgram& ResolvePass::program(Variant variant) {
  auto& program = programs_[variant];
  if (!program) {
    std::vector<std::string> defines{"LOCAL_CAPACITY " + std::to_string(variant.localSortCapacity)};
    if (variant.paper) defines.emplace_back("PAPER_VARIANT");
    if (variant.preintegrated) defines.emplace_back("PREINTEGRATED");
    if (variant.gradientShading) defines.emplace_back("GRADIENT_SHADING");
    program = std::make_unique<ShaderProgram>(gl_, "resolve.comp", defines);
  }
  return *program;
}

void ResolvePass::setSceneUniforms(ShaderProgram& program, const GpuScene& scene) {
  const glm::dmat4& toIndex = scene.patientToIndex();
  const glm::dvec3 dimensions(scene.dimensions());
  const glm::dmat4 toTexture = glm::scale(glm::dmat4(1.0), 1.0 / glm::max(dimensions, 1.0)) *
                               glm::translate(glm::dmat4(1.0), glm::dvec3(0.5)) * toIndex;
  program.set("uBrickSize", scene.brickSize());
  // A quarter voxel wider, so that rounding in the shader's box test never puts a sample of a
  // contributing brick outside (the bricks' ranges cover a voxel beyond each brick anyway).
  const reference::OccupiedBrickBox& occupied = scene.occupiedBox();
  program.set("uOccupiedEmpty", occupied.empty());
  program.set("uOccupiedLow", glm::vec3(occupied.low() - kOccupiedBoxMarginVoxels));
  program.set("uOccupiedHigh", glm::vec3(occupied.high() + kOccupiedBoxMarginVoxels));
  program.set("uPatientToIndex", glm::mat4(toIndex));
  program.set("uDimensions", glm::vec3(dimensions));
  program.set("uPatientToTexture", glm::mat4(toTexture));
  program.set("uTexelSize", glm::vec3(1.0 / glm::max(dimensions, 1.0)));
  program.set("uIndexGradientToPatient", glm::mat3(glm::transpose(glm::dmat3(toIndex))));
}

void ResolvePass::setInputUniforms(ShaderProgram& program, const RenderFrame& frame,
                                   const Inputs& inputs) {
  program.set("uMode", shaderMode(frame.state.renderMode));
  program.set("uUseLists", inputs.useLists);
  program.set("uOpaqueSurfaces", inputs.opaqueSurfaces);
  program.set("uHasVolume", inputs.marchVolume);
  program.set("uJitter", inputs.jitter);
  program.set("uJitterSeed", static_cast<unsigned>(inputs.jitterSeed));
  program.set("uEarlyStop", inputs.earlyStop);
  program.set("uSkipEmpty", inputs.skipEmptyBricks);
  program.set("uStepMm", inputs.stepMm);
  program.set("uBackground", frame.state.background);
  program.set("uSize", frame.size);
}

void ResolvePass::bindResources(const Sources& sources) {
  const FrameTargets& targets = sources.targets;
  gl_.glBindBufferBase(GL_SHADER_STORAGE_BUFFER, ShaderBindings::kListStatisticsBuffer,
                       listFigures_.id());
  sources.nodes.bind();
  gl_.glBindImageTexture(ShaderBindings::kHeadsImage, targets.heads(), 0, GL_FALSE, 0,
                         GL_READ_WRITE, GL_R32UI);
  gl_.glBindImageTexture(ShaderBindings::kCountsImage, targets.counts(), 0, GL_FALSE, 0,
                         GL_READ_WRITE, GL_R32UI);
  gl_.glBindImageTexture(ShaderBindings::kOutputImage, targets.resolved(), 0, GL_FALSE, 0,
                         GL_WRITE_ONLY, GL_RGBA8);
  gl_.glBindImageTexture(ShaderBindings::kSurfacesImage, targets.surfaces(), 0, GL_FALSE, 0,
                         GL_READ_ONLY, GL_RG32UI);
  gl_.glBindTextureUnit(ShaderBindings::kVolumeTexture, sources.scene.volumeTexture());
  gl_.glBindTextureUnit(ShaderBindings::kClassificationTexture, sources.table.texture());
  gl_.glBindTextureUnit(ShaderBindings::kBrickTexture, sources.scene.brickTexture());
  gl_.glBindTextureUnit(ShaderBindings::kPreintegrationTexture,
                        sources.table.preintegrationTexture());
}

void ResolvePass::begin(const Inputs& inputs) {
  inputs_ = inputs;
  (void)program(inputs.variant);  // compiled before the first band is timed
  const ListFigures zeros;
  gl_.glNamedBufferSubData(listFigures_.id(), 0, sizeof zeros, &zeros);
  resolved_ = 0;
  total_ = 0;
}

bool ResolvePass::advance(const RenderFrame& frame, const Sources& sources,
                          PassTimestamps& timestamps, double sliceMs) {
  const ResolveTiles tiles(frame.size);
  total_ = tiles.count();
  ShaderProgram& resolve = program(inputs_.variant);
  frame.applyTo(resolve);
  sources.table.applyTo(resolve);
  setSceneUniforms(resolve, sources.scene);
  setInputUniforms(resolve, frame, inputs_);
  resolve.set("uNodesPerChunk", static_cast<unsigned>(sources.nodes.nodesPerChunk()));
  bindResources(sources);
  resolve.use();
  const bool bounded = std::isfinite(sliceMs);
  const Stopwatch slice;
  while (resolved_ < total_) {
    const Stopwatch piece;
    const std::uint64_t count = tiles_.units(sliceMs - slice.elapsedMs(), total_ - resolved_);
    timestamps.begin(PassTimestamps::kResolvePass);
    if (bounded) {
      for (std::uint64_t i = resolved_; i < resolved_ + count; ++i)
        dispatch(resolve, tiles.tile(i));
    } else {
      dispatch(resolve, tiles.whole());  // one dispatch: no piece to keep short
    }
    timestamps.end(PassTimestamps::kResolvePass);
    resolved_ += count;
    if (bounded) {
      gl_.glFinish();
      tiles_.record(count, piece.elapsedMs());
    }
    if (slice.elapsedMs() >= sliceMs) break;
  }
  if (resolved_ < total_) return false;
  gl_.glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                      GL_SHADER_STORAGE_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
  return true;
}

void ResolvePass::dispatch(ShaderProgram& resolve, const ResolveTiles::Tile& tile) {
  resolve.set("uTileOrigin", tile.origin);
  gl_.glDispatchCompute(tile.workgroups.x, tile.workgroups.y, 1);
}

double ResolvePass::progress() const {
  return total_ > 0 ? static_cast<double>(resolved_) / static_cast<double>(total_) : 0.0;
}

void ResolvePass::present(const VisualState& state, const FrameTargets& targets, GLuint framebuffer,
                          glm::ivec2 size) {
  gl_.glBlitNamedFramebuffer(targets.resolvedFramebuffer(), framebuffer, 0, 0, size.x, size.y, 0, 0,
                             size.x, size.y, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  if (state.renderMode != RenderMode::DepthComplexity) return;
  gl_.glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  gl_.glViewport(0, 0, size.x, size.y);
  gl_.glDisable(GL_DEPTH_TEST);
  gl_.glDisable(GL_BLEND);
  gl_.glBindVertexArray(emptyVertexArray_.id());
  gl_.glBindImageTexture(ShaderBindings::kCountsImage, targets.counts(), 0, GL_FALSE, 0,
                         GL_READ_WRITE, GL_R32UI);
  gl_.glBindBufferBase(GL_SHADER_STORAGE_BUFFER, ShaderBindings::kListStatisticsBuffer,
                       listFigures_.id());
  heatProgram_.set("uBackground", state.background);
  heatProgram_.use();
  gl_.glDrawArrays(GL_TRIANGLES, 0, 3);
}

ResolvePass::ListFigures ResolvePass::readListFigures() {
  gl_.glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
  ListFigures figures;
  gl_.glGetNamedBufferSubData(listFigures_.id(), 0, sizeof figures, &figures);
  return figures;
}

}  // namespace diaphane::render
