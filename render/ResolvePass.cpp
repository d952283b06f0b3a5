#include "render/ResolvePass.h"

#include <glm/gtc/matrix_transform.hpp>
#include <string>
#include <vector>

#include "render/ClassificationTable.h"
#include "render/FrameTargets.h"
#include "render/GpuScene.h"
#include "render/NodeBuffer.h"
#include "render/PassTimestamps.h"
#include "render/RenderFrame.h"
#include "render/ShaderBindings.h"

namespace diaphane::render {
namespace {

// resolve.comp's modes.
constexpr int kModeComposite = 0;
constexpr int kModeMaximumIntensity = 1;
constexpr int kModeDepthComplexity = 2;
constexpr GLuint kWorkgroupSize = 8;  // resolve.comp's local size, in x and y

int shaderMode(RenderMode mode) {
  if (mode == RenderMode::MaximumIntensity) return kModeMaximumIntensity;
  if (mode == RenderMode::DepthComplexity) return kModeDepthComplexity;
  return kModeComposite;
}

GLuint workgroups(int pixels) {
  return (static_cast<GLuint>(pixels) + kWorkgroupSize - 1) / kWorkgroupSize;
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
  program.set("uGradientShading", frame.state.gradientShading);
  program.set("uJitter", inputs.jitter);
  program.set("uJitterSeed", static_cast<unsigned>(inputs.jitterSeed));
  program.set("uEarlyStop", inputs.earlyStop);
  program.set("uSkipEmpty", inputs.skipEmptyBricks);
  program.set("uStepMm", inputs.stepMm);
  program.set("uBackground", frame.state.background);
  program.set("uSize", frame.size);
}

void ResolvePass::bindResources(const GpuScene& scene, const ClassificationTable& table,
                                const NodeBuffer& nodes, const FrameTargets& targets) {
  const ListFigures zeros;
  gl_.glNamedBufferSubData(listFigures_.id(), 0, sizeof zeros, &zeros);
  gl_.glBindBufferBase(GL_SHADER_STORAGE_BUFFER, ShaderBindings::kListStatisticsBuffer,
                       listFigures_.id());
  nodes.bind();
  gl_.glBindImageTexture(ShaderBindings::kHeadsImage, targets.heads(), 0, GL_FALSE, 0,
                         GL_READ_WRITE, GL_R32UI);
  gl_.glBindImageTexture(ShaderBindings::kCountsImage, targets.counts(), 0, GL_FALSE, 0,
                         GL_READ_WRITE, GL_R32UI);
  gl_.glBindImageTexture(ShaderBindings::kOutputImage, targets.resolved(), 0, GL_FALSE, 0,
                         GL_WRITE_ONLY, GL_RGBA8);
  gl_.glBindImageTexture(ShaderBindings::kSurfacesImage, targets.surfaces(), 0, GL_FALSE, 0,
                         GL_READ_ONLY, GL_RG32UI);
  gl_.glBindTextureUnit(ShaderBindings::kVolumeTexture, scene.volumeTexture());
  gl_.glBindTextureUnit(ShaderBindings::kClassificationTexture, table.texture());
  gl_.glBindTextureUnit(ShaderBindings::kBrickTexture, scene.brickTexture());
}

void ResolvePass::run(const RenderFrame& frame, const Inputs& inputs, const GpuScene& scene,
                      const ClassificationTable& table, const NodeBuffer& nodes,
                      const FrameTargets& targets, GLuint framebuffer, PassTimestamps& timestamps) {
  ShaderProgram& resolve = program(inputs.variant);
  frame.applyTo(resolve);
  table.applyTo(resolve);
  setSceneUniforms(resolve, scene);
  setInputUniforms(resolve, frame, inputs);
  resolve.set("uNodesPerChunk", static_cast<unsigned>(nodes.nodesPerChunk()));
  bindResources(scene, table, nodes, targets);
  timestamps.mark(PassTimestamps::kResolveStart);
  resolve.use();
  gl_.glDispatchCompute(workgroups(frame.size.x), workgroups(frame.size.y), 1);
  gl_.glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                      GL_SHADER_STORAGE_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
  present(frame.state, targets, framebuffer, frame.size);
  timestamps.mark(PassTimestamps::kResolveEnd);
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
