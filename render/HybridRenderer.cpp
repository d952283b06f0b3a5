#include "HybridRenderer.h"

#include <QOpenGLContext>
#include <QOpenGLVersionFunctionsFactory>
#include <algorithm>
#include <array>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <stdexcept>

#include "GpuMemoryCheck.h"
#include "GpuScene.h"
#include "NodeBuffer.h"
#include "ShaderProgram.h"
#include "reference/ClassificationLut.h"

namespace diaphane::render {
namespace {

constexpr GLuint kEndOfList = 0xFFFFFFFFU;
constexpr int kModeComposite = 0;
constexpr int kModeMaximumIntensity = 1;
constexpr int kModeDepthComplexity = 2;
constexpr double kGrowth = 1.25;  // headroom when sizing the node buffer
// The resolve's local sort size unless the settings choose one (fraglist.glsl, LOCAL_CAPACITY).
constexpr int kDefaultLocalSort = 64;
// How far the opaque depth pre-pass is pushed back (glPolygonOffset: times the depth slope, and
// in units of the depth buffer's resolution at the triangle's depth).
constexpr float kPrePassOffsetFactor = 1.0F;
constexpr float kPrePassOffsetUnits = 4.0F;

int shaderMode(RenderMode mode) {
  if (mode == RenderMode::MaximumIntensity) return kModeMaximumIntensity;
  if (mode == RenderMode::DepthComplexity) return kModeDepthComplexity;
  return kModeComposite;
}

// The classification table depends on these parts of the state only.
bool sameClassification(const VisualState& a, const VisualState& b) {
  const bool mipA = a.renderMode == RenderMode::MaximumIntensity;
  const bool mipB = b.renderMode == RenderMode::MaximumIntensity;
  return a.windowing == b.windowing && a.transferFunction == b.transferFunction &&
         a.colorAdjustment == b.colorAdjustment && mipA == mipB;
}

// Timestamps rather than GL_TIME_ELAPSED: llvmpipe returned nonsense for an elapsed-time query
// around the first work of a context.
double elapsedMs(QOpenGLFunctions_4_5_Core& gl, GLuint from, GLuint to) {
  GLuint64 start = 0;
  GLuint64 end = 0;
  gl.glGetQueryObjectui64v(from, GL_QUERY_RESULT, &start);
  gl.glGetQueryObjectui64v(to, GL_QUERY_RESULT, &end);
  return end > start ? static_cast<double>(end - start) * 1e-6 : 0.0;
}

}  // namespace

struct HybridRenderer::Frame {
  const VisualState& state;
  glm::ivec2 size;
  glm::mat4 viewProjection;
  glm::mat4 inverseViewProjection;
  bool depthPrePass;
};

HybridRenderer::HybridRenderer() {
  QOpenGLContext* context = QOpenGLContext::currentContext();
  if (context == nullptr) throw std::runtime_error("no current OpenGL context");
  gl_ = QOpenGLVersionFunctionsFactory::get<QOpenGLFunctions_4_5_Core>(context);
  if (gl_ == nullptr) throw std::runtime_error("OpenGL 4.5 core functions are not available");
  queryLimits();
  memory_ = std::make_unique<GpuMemoryCheck>(*gl_);
  scene_ = std::make_unique<GpuScene>(*gl_, *memory_);
  depthProgram_ = std::make_unique<ShaderProgram>(*gl_, "mesh.vert", "depth.frag");
  fragmentsProgram_ = std::make_unique<ShaderProgram>(*gl_, "mesh.vert", "fragments.frag");
  surfacesProgram_ = std::make_unique<ShaderProgram>(*gl_, "mesh.vert", "fragments.frag",
                                                     std::vector<std::string>{"OPAQUE_SURFACES"});
  heatProgram_ = std::make_unique<ShaderProgram>(*gl_, "fullscreen.vert", "heatmap.frag");
  (void)resolveProgram({false, kDefaultLocalSort});  // the usual variant, compiled up front
  gl_->glCreateTextures(GL_TEXTURE_1D, 1, &lut_);
  gl_->glCreateBuffers(1, &listStatistics_);
  gl_->glNamedBufferData(listStatistics_, 3 * sizeof(GLuint), nullptr, GL_DYNAMIC_COPY);
  gl_->glCreateVertexArrays(1, &emptyVertexArray_);
  gl_->glCreateQueries(GL_TIMESTAMP, static_cast<GLsizei>(timers_.size()), timers_.data());
  setSettings(settings_);
}

HybridRenderer::~HybridRenderer() {
  const GLuint textures[] = {heads_, counts_, depth_, lut_, surfaces_};
  gl_->glDeleteTextures(5, textures);
  gl_->glDeleteFramebuffers(1, &surfacesFramebuffer_);
  gl_->glDeleteFramebuffers(1, &depthFramebuffer_);
  gl_->glDeleteFramebuffers(1, &headsFramebuffer_);
  gl_->glDeleteFramebuffers(1, &resolvedFramebuffer_);
  gl_->glDeleteTextures(1, &resolved_);
  gl_->glDeleteBuffers(1, &listStatistics_);
  gl_->glDeleteVertexArrays(1, &emptyVertexArray_);
  gl_->glDeleteQueries(static_cast<GLsizei>(timers_.size()), timers_.data());
}

void HybridRenderer::queryLimits() {
  limits_ = GlLimits::query(*gl_);
  if (limits_.maxShaderStorageBufferBindings < 6) {
    throw std::runtime_error("the GPU offers fewer than 6 shader storage bindings");
  }
}

bool HybridRenderer::setCase(const Case& shownCase) {
  case_ = &shownCase;
  memory_->forgetFailure();
  refusedNodeLimit_.reset();  // a new case may fit where the last one did not
  memory_->discardPendingErrors();  // not the upload's
  const bool ok = scene_->upload(shownCase, volumeLimits());
  previousFragments_ = 0;
  lastFrame_.reset();  // a new case: nothing kept applies
  lutState_.reset();   // its bricks need classifying
  keptLists_.reset();
  return ok;
}

const std::string& HybridRenderer::sceneError() const { return scene_->error(); }

const std::optional<VolumeResampling>& HybridRenderer::volumeResampling() const { return scene_->resampling(); }

const std::optional<GpuAllocationFailure>& HybridRenderer::gpuMemoryFailure() const {
  return memory_->latestFailure();
}

bool HybridRenderer::contextWasReset() { return gl_->glGetGraphicsResetStatus() != GL_NO_ERROR; }

VolumeTextureLimits HybridRenderer::volumeLimits() const {
  const int gpu = std::max(1, limits_.max3dTextureSize);
  return {settings_.max3dTextureSize > 0 ? std::min(settings_.max3dTextureSize, gpu) : gpu,
          settings_.volumeBudgetBytes};
}

void HybridRenderer::setSettings(const RendererSettings& settings) {
  const bool chunkingChanged = !nodes_ || settings.maxChunkBytes != settings_.maxChunkBytes;
  const bool volumeLimitsChanged = settings.max3dTextureSize != settings_.max3dTextureSize ||
                                   settings.volumeBudgetBytes != settings_.volumeBudgetBytes ||
                                   settings.simulatedAllocationLimitBytes != settings_.simulatedAllocationLimitBytes;
  settings_ = settings;
  memory_->setSimulatedLimit(settings.simulatedAllocationLimitBytes);
  if (chunkingChanged) {
    const auto limit = static_cast<std::uint64_t>(limits_.maxShaderStorageBlockSize);
    const std::uint64_t chunk = settings.maxChunkBytes > 0 ? std::min(settings.maxChunkBytes, limit) : limit;
    nodes_ = std::make_unique<NodeBuffer>(*gl_, chunk);
    keptLists_.reset();  // a new node buffer holds no lists
  }
  if (volumeLimitsChanged && case_ != nullptr) (void)setCase(*case_);  // the error stays in sceneError()
}

ShaderProgram& HybridRenderer::resolveProgram(ResolveVariant variant) {
  auto& program = resolvePrograms_[variant];
  if (!program) {  // compiled once, on first use
    std::vector<std::string> defines{"LOCAL_CAPACITY " + std::to_string(variant.localSortCapacity)};
    if (variant.paper) defines.emplace_back("PAPER_VARIANT");
    program = std::make_unique<ShaderProgram>(*gl_, "resolve.comp", defines);
    program->set("uVolume", 0);
    program->set("uLut", 1);
    program->set("uBricks", 2);
    if (lutUniforms_) applyLutUniforms(*program);
  }
  return *program;
}

// The local sort's size: lists up to it are insertion-sorted in local arrays, longer ones
// merge-sorted in place. 16, 32, 64 and 128 measured the same within noise on llvmpipe
// (docs/benchmarks.md), so 64 unless the settings fix another.
int HybridRenderer::localSortCapacity() const {
  return settings_.localSortCapacity > 0 ? settings_.localSortCapacity : kDefaultLocalSort;
}

void HybridRenderer::applyLutUniforms(ShaderProgram& program) const {
  program.set("uLutFirstHu", lutUniforms_->firstHu);
  program.set("uLutSpacingHu", lutUniforms_->spacingHu);
  program.set("uLutEntries", lutUniforms_->entries);
  program.set("uLutClamps", lutUniforms_->clamps);
  program.set("uUnitDistanceMm", lutUniforms_->unitDistanceMm);
}

double HybridRenderer::stepMm() const {
  if (settings_.stepMm > 0.0) return settings_.stepMm;
  const glm::dvec3 spacing = scene_->hasVolume() ? scene_->spacing() : glm::dvec3(1.0);
  return 0.5 * std::min({spacing.x, spacing.y, spacing.z});
}

std::uint64_t HybridRenderer::budgetNodes() const {
  const std::uint64_t budget = std::min(settings_.nodeBudgetBytes / NodeBuffer::kNodeBytes, nodes_->addressableNodes());
  return refusedNodeLimit_ ? std::min(budget, *refusedNodeLimit_) : budget;
}

// Every resize of the node buffer goes through here. When the GPU refuses the storage, half of
// it becomes the most this renderer asks for, and the budget fallback leaves segments out to fit.
void HybridRenderer::resizeNodes(std::uint64_t nodes) {
  nodes_->resize(std::min(nodes, budgetNodes()));
  while (!memory_->succeeded(GpuResource::NodeBuffer, nodes_->bytes()) && nodes_->capacity() > 0) {
    refusedNodeLimit_ = nodes_->capacity() / 2;
    nodes_->resize(std::min(nodes, budgetNodes()));
  }
}

void HybridRenderer::recreateTexture(GLuint& texture, GLenum format, glm::ivec2 size) {
  gl_->glDeleteTextures(1, &texture);
  gl_->glCreateTextures(GL_TEXTURE_2D, 1, &texture);
  gl_->glTextureStorage2D(texture, 1, format, size.x, size.y);
}

// A framebuffer with `color` as its first colour attachment (0: none) and `depth` (0: none).
void HybridRenderer::recreateFramebuffer(GLuint& framebuffer, GLuint color, GLuint depth) {
  gl_->glDeleteFramebuffers(1, &framebuffer);
  gl_->glCreateFramebuffers(1, &framebuffer);
  if (color != 0) gl_->glNamedFramebufferTexture(framebuffer, GL_COLOR_ATTACHMENT0, color, 0);
  else gl_->glNamedFramebufferDrawBuffer(framebuffer, GL_NONE);
  if (depth != 0) gl_->glNamedFramebufferTexture(framebuffer, GL_DEPTH_ATTACHMENT, depth, 0);
}

// False, with no target left, when the GPU refused them; the next frame tries again.
bool HybridRenderer::ensureFrameTargets(glm::ivec2 size) {
  if (size == targetSize_) return true;
  targetSize_ = glm::ivec2(0);
  recreateTexture(heads_, GL_R32UI, size);
  recreateTexture(counts_, GL_R32UI, size);
  recreateTexture(depth_, GL_DEPTH_COMPONENT32F, size);
  recreateTexture(resolved_, GL_RGBA8, size);
  recreateTexture(surfaces_, GL_RG32UI, size);
  constexpr std::uint64_t kTargetBytesPerPixel = 4 + 4 + 4 + 4 + 8;
  const std::uint64_t bytes = kTargetBytesPerPixel * static_cast<std::uint64_t>(size.x) * static_cast<std::uint64_t>(size.y);
  if (!memory_->succeeded(GpuResource::FrameTargets, bytes)) {
    releaseFrameTargets();
    return false;
  }
  recreateFramebuffer(depthFramebuffer_, 0, depth_);
  recreateFramebuffer(resolvedFramebuffer_, resolved_, 0);
  recreateFramebuffer(headsFramebuffer_, heads_, 0);
  recreateFramebuffer(surfacesFramebuffer_, surfaces_, depth_);
  targetSize_ = size;
  return true;
}

void HybridRenderer::releaseFrameTargets() {
  for (GLuint* texture : {&heads_, &counts_, &depth_, &resolved_, &surfaces_}) {
    gl_->glDeleteTextures(1, texture);
    *texture = 0;
  }
  for (GLuint* framebuffer : {&depthFramebuffer_, &resolvedFramebuffer_, &headsFramebuffer_, &surfacesFramebuffer_}) {
    gl_->glDeleteFramebuffers(1, framebuffer);
    *framebuffer = 0;
  }
  targetSize_ = glm::ivec2(0);
  keptLists_.reset();  // their heads are gone
}

// What a frame shows when it cannot be rendered: the background alone.
void HybridRenderer::clearTarget(const VisualState& state, GLuint framebuffer) {
  const std::array<GLfloat, 4> background{state.background.r, state.background.g, state.background.b, 1.0F};
  gl_->glClearNamedFramebufferfv(framebuffer, GL_COLOR, 0, background.data());
}

void HybridRenderer::noteSceneState() {
  statistics_.volumeResampled = scene_->resampling().has_value();
  statistics_.gpuMemoryFailure = memory_->latestFailure();
}

void HybridRenderer::updateClassification(const VisualState& state) {
  if (lutState_ && sameClassification(*lutState_, state)) return;
  GLint maxTextureSize = 0;
  gl_->glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTextureSize);
  const reference::ClassificationLut table(
      state,
      state.renderMode == RenderMode::MaximumIntensity ? reference::LutPurpose::MaximumIntensity
                                                       : reference::LutPurpose::Compositing,
      std::min(maxTextureSize, reference::ClassificationLut::kDefaultMaxEntries));
  const int entries = table.entryCount();
  gl_->glDeleteTextures(1, &lut_);
  gl_->glCreateTextures(GL_TEXTURE_1D, 1, &lut_);
  gl_->glTextureStorage1D(lut_, 1, GL_RGBA32F, entries);
  gl_->glTextureSubImage1D(lut_, 0, 0, entries, GL_RGBA, GL_FLOAT, table.entries().data());
  lutBytes_ = static_cast<std::uint64_t>(entries) * 16U;
  // Outside the table a compositing sample is transparent too: with every entry transparent the
  // volume adds nothing anywhere, and the march can be left out.
  lutTransparent_ = table.transparentEverywhere();
  scene_->classifyBricks(table);
  lutUniforms_ = LutUniforms{static_cast<float>(table.firstHu()), static_cast<float>(table.spacingHu()), entries,
                             table.purpose() == reference::LutPurpose::MaximumIntensity,
                             static_cast<float>(table.unitDistanceMm())};
  for (auto& [variant, program] : resolvePrograms_) applyLutUniforms(*program);
  lutState_ = state;
}

// Whether the ROI's mesh clipping would discard every fragment of a segment with this box.
bool HybridRenderer::clipsAway(const RegionOfInterest& roi, const Bounds& bounds) const {
  return settings_.skipMeshesOutsideRoi && roi.enabled && roi.clipMeshes && !roi.mayOverlap(bounds);
}

std::vector<std::size_t> HybridRenderer::drawnSegments(const VisualState& state) const {
  std::vector<std::size_t> order = settings_.drawOrder;
  if (order.empty()) {
    for (std::size_t i = 0; i < scene_->segments().size(); ++i) order.push_back(i);
  }
  std::vector<std::size_t> drawn;
  if (!usesMeshes(state.renderMode)) return drawn;
  for (const std::size_t i : order) {
    if (i >= scene_->segments().size() || i >= state.segments.size()) continue;
    const SegmentAppearance& look = state.segments[i];
    const SegmentRange& range = scene_->segments()[i];
    if (!look.visible || look.opacity <= 0.0F || range.indexCount == 0) continue;
    if (clipsAway(state.roi, range.bounds)) continue;
    drawn.push_back(i);
  }
  return drawn;
}

bool HybridRenderer::canReuse(const VisualState& state, const glm::dmat4& view, const glm::dmat4& projection,
                              glm::ivec2 size) const {
  return settings_.reuseUnchangedFrames && lastFrame_ && lastFrame_->size == size && lastFrame_->view == view &&
         lastFrame_->projection == projection && lastFrame_->settings == settings_ && lastFrame_->state == state;
}

void HybridRenderer::render(const VisualState& state, const glm::dmat4& view,
                            const glm::dmat4& projection, GLuint framebuffer, glm::ivec2 size) {
  if (canReuse(state, view, projection, size)) {
    // Nothing it depends on changed: the kept result (and, for the heat map, the kept counts)
    // give the same pixels without running a pass.
    while (gl_->glGetError() != GL_NO_ERROR) {}
    presentResolved(state, framebuffer, size);
    statistics_.reusedPreviousFrame = true;
    statistics_.depthPassMs = statistics_.listPassMs = statistics_.resolvePassMs = statistics_.totalGpuMs = 0.0;
    statistics_.attempts = 0;
    statistics_.volumeMarched = false;
    statistics_.glErrors = 0;
    while (gl_->glGetError() != GL_NO_ERROR) ++statistics_.glErrors;
    noteSceneState();
    return;
  }
  lastFrame_.reset();  // kept only once this frame has completed
  statistics_ = FrameStatistics{};
  memory_->discardPendingErrors();  // errors before this frame are not ours
  (void)memory_->takeOtherErrors();
  if (!ensureFrameTargets(size)) {
    clearTarget(state, framebuffer);
    statistics_.frameSkipped = true;
    statistics_.glErrors = memory_->takeOtherErrors();
    while (gl_->glGetError() != GL_NO_ERROR) ++statistics_.glErrors;
    noteSceneState();
    return;
  }
  updateClassification(state);
  const glm::dmat4 viewProjection = projection * view;
  const Frame frame{state, size, glm::mat4(viewProjection), glm::mat4(glm::inverse(viewProjection)),
                    state.renderMode != RenderMode::DepthComplexity};
  (void)resolveProgram({settings_.paperVariant, localSortCapacity()});  // compiled before its uniforms are set
  setCommonUniforms(frame);
  const std::vector<std::size_t> drawn = drawnSegments(state);
  statistics_.segmentsDrawn = drawn.size();
  const bool surfacesOnly = drawsOpaqueSurfacesOnly(frame, drawn);
  statistics_.opaqueSurfacesOnly = surfacesOnly;
  const bool useLists = !drawn.empty() && !surfacesOnly;
  if (surfacesOnly) drawOpaqueSurfaces(frame, drawn);
  const bool listsRan = useLists && provideLists(frame, drawn);
  resolve(frame, framebuffer, useLists, surfacesOnly);
  collectStatistics(listsRan || surfacesOnly);
  statistics_.meshBytes = scene_->meshBytes();
  statistics_.textureBytes = scene_->textureBytes() + lutBytes_ +
                             std::uint64_t{12} * static_cast<std::uint64_t>(size.x) *
                                 static_cast<std::uint64_t>(size.y);
  statistics_.glErrors += memory_->takeOtherErrors();
  while (gl_->glGetError() != GL_NO_ERROR) ++statistics_.glErrors;
  noteSceneState();
  lastFrame_ = LastFrame{state, view, projection, size, settings_};
}

void HybridRenderer::setCommonUniforms(const Frame& frame) {
  const RegionOfInterest& roi = frame.state.roi;
  const glm::mat4 patientToRoi(roi.patientToUnit());
  const glm::vec2 viewport(frame.size);
  std::vector<ShaderProgram*> programs{depthProgram_.get(), fragmentsProgram_.get(), surfacesProgram_.get()};
  for (auto& [variant, program] : resolvePrograms_) programs.push_back(program.get());
  for (ShaderProgram* program : programs) {
    program->set("uViewProjection", frame.viewProjection);
    program->set("uInverseViewProjection", frame.inverseViewProjection);
    program->set("uViewport", viewport);
    program->set("uRoiEnabled", roi.enabled);
    program->set("uRoiIsSphere", roi.shape == RoiShape::Sphere);
    program->set("uPatientToRoi", patientToRoi);
    program->set("uClipMeshes", roi.enabled && roi.clipMeshes);
  }
}

void HybridRenderer::drawSegment(std::size_t segment) {
  const SegmentRange& range = scene_->segments()[segment];
  gl_->glDrawElementsBaseVertex(GL_TRIANGLES, range.indexCount, GL_UNSIGNED_INT,
                                reinterpret_cast<const void*>(range.firstIndexByte), range.baseVertex);
}

void HybridRenderer::runListPass(const Frame& frame, const std::vector<std::size_t>& drawn,
                                 bool depthPrePass) {
  gl_->glBindFramebuffer(GL_FRAMEBUFFER, depthFramebuffer_);
  gl_->glViewport(0, 0, frame.size.x, frame.size.y);
  gl_->glDisable(GL_CULL_FACE);  // two-sided: every crossing counts
  gl_->glDisable(GL_BLEND);
  gl_->glEnable(GL_DEPTH_TEST);
  gl_->glDepthMask(GL_TRUE);
  gl_->glClearDepth(1.0);
  gl_->glClear(GL_DEPTH_BUFFER_BIT);
  gl_->glBindVertexArray(scene_->vertexArray());
  gl_->glQueryCounter(timers_[0], GL_TIMESTAMP);
  if (depthPrePass) {
    depthProgram_->use();
    gl_->glDepthFunc(GL_LESS);
    // Window z cannot order surfaces closer than its resolution (with a 0.01 mm near plane,
    // about 0.5 mm at 300 mm and 6 mm at a metre), and the list pass must never reject a
    // fragment in front of an opaque surface; so the pre-pass depth is pushed back a few units.
    // A fragment kept just behind an opaque surface costs a node and no colour: the resolve
    // sorts by t, and the opaque one in front hides it exactly (alpha 255).
    gl_->glEnable(GL_POLYGON_OFFSET_FILL);
    gl_->glPolygonOffset(kPrePassOffsetFactor, kPrePassOffsetUnits);
    for (const std::size_t segment : drawn) {
      if (frame.state.segments[segment].opacity >= 1.0F) drawSegment(segment);
    }
    gl_->glDisable(GL_POLYGON_OFFSET_FILL);
  }
  gl_->glQueryCounter(timers_[1], GL_TIMESTAMP);
  // Cleared as a colour attachment: llvmpipe orders such a clear with the draws that follow,
  // which it did not always do for glClearTexImage (lists of later draws were lost in some tiles).
  const GLuint endOfList[4] = {kEndOfList, kEndOfList, kEndOfList, kEndOfList};
  gl_->glClearNamedFramebufferuiv(headsFramebuffer_, GL_COLOR, 0, endOfList);
  nodes_->resetCounter();
  nodes_->bind();
  gl_->glBindImageTexture(0, heads_, 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  fragmentsProgram_->use();
  fragmentsProgram_->set("uCapacity", static_cast<unsigned>(std::min<std::uint64_t>(nodes_->capacity(), kEndOfList - 1)));
  fragmentsProgram_->set("uNodesPerChunk", static_cast<unsigned>(nodes_->nodesPerChunk()));
  gl_->glDepthFunc(GL_LEQUAL);  // an opaque surface passes against its own pre-pass depth
  gl_->glDepthMask(GL_FALSE);
  for (const std::size_t segment : drawn) {
    const SegmentAppearance& look = frame.state.segments[segment];
    fragmentsProgram_->set("uColor", glm::vec4(look.color, look.opacity));
    drawSegment(segment);
  }
  gl_->glQueryCounter(timers_[2], GL_TIMESTAMP);
  gl_->glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
  gl_->glDepthMask(GL_TRUE);
  gl_->glDisable(GL_DEPTH_TEST);
}

// Every drawn segment opaque (and a mode with the pre-pass): the nearest fragment per pixel is all
// the resolve needs, and the depth test finds it without a list.
bool HybridRenderer::drawsOpaqueSurfacesOnly(const Frame& frame, const std::vector<std::size_t>& drawn) const {
  if (!settings_.skipListsForOpaqueMeshes || !frame.depthPrePass || drawn.empty()) return false;
  return std::all_of(drawn.begin(), drawn.end(),
                     [&](std::size_t segment) { return frame.state.segments[segment].opacity >= 1.0F; });
}

void HybridRenderer::drawOpaqueSurfaces(const Frame& frame, const std::vector<std::size_t>& drawn) {
  gl_->glBindFramebuffer(GL_FRAMEBUFFER, surfacesFramebuffer_);
  gl_->glViewport(0, 0, frame.size.x, frame.size.y);
  gl_->glDisable(GL_CULL_FACE);  // two-sided, as in the list pass
  gl_->glDisable(GL_BLEND);
  gl_->glEnable(GL_DEPTH_TEST);
  gl_->glDepthMask(GL_TRUE);
  gl_->glDepthFunc(GL_LESS);
  const GLuint none[4] = {0U, 0x7F800000U, 0U, 0U};  // t = +inf: no surface
  gl_->glClearNamedFramebufferuiv(surfacesFramebuffer_, GL_COLOR, 0, none);
  gl_->glClearNamedFramebufferfv(surfacesFramebuffer_, GL_DEPTH, 0, std::array<GLfloat, 1>{1.0F}.data());
  gl_->glBindVertexArray(scene_->vertexArray());
  gl_->glQueryCounter(timers_[0], GL_TIMESTAMP);
  surfacesProgram_->use();
  for (const std::size_t segment : drawn) {
    const SegmentAppearance& look = frame.state.segments[segment];
    surfacesProgram_->set("uColor", glm::vec4(look.color, look.opacity));
    drawSegment(segment);
  }
  gl_->glQueryCounter(timers_[1], GL_TIMESTAMP);
  gl_->glQueryCounter(timers_[2], GL_TIMESTAMP);
  gl_->glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT);
  gl_->glDisable(GL_DEPTH_TEST);
}

HybridRenderer::ListInputs HybridRenderer::listInputs(const Frame& frame, const std::vector<std::size_t>& drawn) const {
  ListInputs inputs;
  inputs.viewProjection = frame.viewProjection;
  inputs.size = frame.size;
  inputs.drawn = drawn;
  for (const std::size_t segment : drawn) {
    const SegmentAppearance& look = frame.state.segments[segment];
    inputs.colors.emplace_back(look.color, look.opacity);
  }
  inputs.depthPrePass = frame.depthPrePass;
  inputs.clipMeshes = frame.state.roi.enabled && frame.state.roi.clipMeshes;
  if (inputs.clipMeshes) inputs.roi = frame.state.roi;
  inputs.nodeBudgetBytes = settings_.nodeBudgetBytes;
  inputs.maxChunkBytes = settings_.maxChunkBytes;
  return inputs;
}

bool HybridRenderer::provideLists(const Frame& frame, const std::vector<std::size_t>& drawn) {
  ListInputs inputs = listInputs(frame, drawn);
  if (settings_.reuseUnchangedLists && keptLists_ && keptLists_->inputs == inputs) {
    // The resolve leaves the lists as it found them (long ones sorted in place, with their new
    // heads written back), so resolving them again gives the same fragments in the same order.
    const FrameStatistics& kept = keptLists_->statistics;
    statistics_.fragments = kept.fragments;
    statistics_.fragmentsNeeded = kept.fragmentsNeeded;
    statistics_.fallbackActive = kept.fallbackActive;
    statistics_.omittedSegments = kept.omittedSegments;
    statistics_.nodeCapacity = kept.nodeCapacity;
    statistics_.nodeBytes = kept.nodeBytes;
    statistics_.nodeChunks = kept.nodeChunks;
    statistics_.listsReused = true;
    return false;
  }
  keptLists_.reset();
  buildLists(frame, drawn);
  keptLists_ = KeptLists{std::move(inputs), statistics_};
  return true;
}

void HybridRenderer::buildLists(const Frame& frame, std::vector<std::size_t> drawn) {
  const std::uint64_t pixels = static_cast<std::uint64_t>(frame.size.x) * static_cast<std::uint64_t>(frame.size.y);
  // Sized from the previous frame, with headroom, so that a steady view needs one pass.
  const auto wanted = std::min(budgetNodes(), std::max<std::uint64_t>(
      pixels, static_cast<std::uint64_t>(std::ceil(static_cast<double>(previousFragments_) * kGrowth))));
  if (nodes_->capacity() < wanted || nodes_->capacity() > 4 * wanted) resizeNodes(wanted);
  for (;;) {
    runListPass(frame, drawn, frame.depthPrePass);
    ++statistics_.attempts;
    const std::uint64_t needed = nodes_->readCounter();
    if (statistics_.attempts == 1) statistics_.fragmentsNeeded = needed;
    if (needed <= nodes_->capacity()) {
      statistics_.fragments = needed;
      previousFragments_ = needed;
      break;
    }
    // The budget may have dropped: the GPU can refuse a node buffer (resizeNodes).
    const std::uint64_t budget = budgetNodes();
    if (needed > budget) {
      drawn = leaveOutUntilFits(frame, drawn, budget);
      resizeNodes(budget);
      continue;  // the kept segments fit by construction, unless the GPU refused the budget
    }
    resizeNodes(std::min(budget, static_cast<std::uint64_t>(std::ceil(static_cast<double>(needed) * kGrowth))));
  }
  statistics_.nodeCapacity = nodes_->capacity();
  statistics_.nodeBytes = nodes_->bytes();
  statistics_.nodeChunks = nodes_->chunkCount();
}

std::vector<std::uint64_t> HybridRenderer::countPerSegment(const Frame& frame,
                                                           const std::vector<std::size_t>& drawn) {
  // Counting only (capacity 0), without the pre-pass: an upper bound that holds whichever
  // segments are later left out.
  const std::uint64_t capacity = nodes_->capacity();
  resizeNodes(0);
  std::vector<std::uint64_t> counts;
  for (const std::size_t segment : drawn) {
    runListPass(frame, {segment}, false);  // the counter restarts at 0 for each pass
    counts.push_back(nodes_->readCounter());
  }
  resizeNodes(capacity);
  return counts;
}

std::vector<std::size_t> HybridRenderer::leaveOutUntilFits(const Frame& frame,
                                                           std::vector<std::size_t> drawn,
                                                           std::uint64_t budget) {
  const std::vector<std::uint64_t> counts = countPerSegment(frame, drawn);
  std::vector<std::size_t> order(drawn.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  // The documented order: the most transparent segment goes first, then the one with the most
  // fragments, then the one drawn last in the case; so the same scene always loses the same
  // segments, whatever the draw order.
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const float opacityA = frame.state.segments[drawn[a]].opacity;
    const float opacityB = frame.state.segments[drawn[b]].opacity;
    if (opacityA != opacityB) return opacityA < opacityB;
    if (counts[a] != counts[b]) return counts[a] > counts[b];
    return drawn[a] > drawn[b];
  });
  std::uint64_t total = 0;
  for (const std::uint64_t count : counts) total += count;
  std::vector<bool> omitted(drawn.size(), false);
  for (const std::size_t i : order) {
    if (total <= budget) break;
    omitted[i] = true;
    total -= counts[i];
  }
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < drawn.size(); ++i) {
    if (omitted[i]) statistics_.omittedSegments.push_back(drawn[i]);
    else kept.push_back(drawn[i]);
  }
  std::sort(statistics_.omittedSegments.begin(), statistics_.omittedSegments.end());
  statistics_.fallbackActive = true;
  return kept;
}

void HybridRenderer::resolve(const Frame& frame, GLuint framebuffer, bool useLists, bool opaqueSurfaces) {
  const int capacity = localSortCapacity();
  statistics_.localSortCapacity = capacity;
  ShaderProgram& program = resolveProgram({settings_.paperVariant, capacity});
  const bool hasVolume = scene_->hasVolume() && usesVolume(frame.state.renderMode) &&
                         !(settings_.skipTransparentVolume && lutTransparent_);
  statistics_.volumeMarched = hasVolume;
  // Maximum intensity reads every sample; its table never marks a brick empty anyway.
  const bool skipBricks = hasVolume && settings_.skipEmptyBricks && frame.state.renderMode != RenderMode::MaximumIntensity;
  statistics_.sampledBrickFraction = skipBricks ? scene_->contributingBrickFraction() : 1.0;
  const glm::dmat4& toIndex = scene_->patientToIndex();
  const glm::dvec3 dimensions(scene_->dimensions());
  const glm::dmat4 toTexture = glm::scale(glm::dmat4(1.0), 1.0 / glm::max(dimensions, 1.0)) *
                               glm::translate(glm::dmat4(1.0), glm::dvec3(0.5)) * toIndex;
  program.set("uMode", shaderMode(frame.state.renderMode));
  program.set("uUseLists", useLists);
  program.set("uOpaqueSurfaces", opaqueSurfaces);
  program.set("uHasVolume", hasVolume);
  program.set("uGradientShading", frame.state.gradientShading);
  program.set("uJitter", settings_.jitter);
  program.set("uJitterSeed", static_cast<unsigned>(settings_.jitterSeed));
  program.set("uEarlyStop", settings_.earlyStop);
  program.set("uSkipEmpty", skipBricks);
  program.set("uBrickSize", scene_->brickSize());
  program.set("uStepMm", static_cast<float>(stepMm()));
  program.set("uBackground", frame.state.background);
  program.set("uPatientToIndex", glm::mat4(toIndex));
  program.set("uDimensions", glm::vec3(dimensions));
  program.set("uPatientToTexture", glm::mat4(toTexture));
  program.set("uTexelSize", glm::vec3(1.0 / glm::max(dimensions, 1.0)));
  program.set("uIndexGradientToPatient", glm::mat3(glm::transpose(glm::dmat3(toIndex))));
  program.set("uNodesPerChunk", static_cast<unsigned>(nodes_->nodesPerChunk()));
  const GLuint zeros[3] = {0, 0, 0};
  gl_->glNamedBufferSubData(listStatistics_, 0, sizeof zeros, zeros);
  gl_->glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, listStatistics_);
  nodes_->bind();
  gl_->glBindImageTexture(0, heads_, 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  gl_->glBindImageTexture(1, counts_, 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  gl_->glBindTextureUnit(0, scene_->volumeTexture());
  gl_->glBindTextureUnit(1, lut_);
  gl_->glBindTextureUnit(2, scene_->brickTexture());
  gl_->glBindImageTexture(2, resolved_, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA8);
  gl_->glBindImageTexture(3, surfaces_, 0, GL_FALSE, 0, GL_READ_ONLY, GL_RG32UI);
  program.set("uSize", frame.size);
  gl_->glQueryCounter(timers_[3], GL_TIMESTAMP);
  program.use();
  gl_->glDispatchCompute(static_cast<GLuint>((frame.size.x + 7) / 8), static_cast<GLuint>((frame.size.y + 7) / 8), 1);
  gl_->glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                       GL_SHADER_STORAGE_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
  presentResolved(frame.state, framebuffer, frame.size);
  gl_->glQueryCounter(timers_[4], GL_TIMESTAMP);
}

// Copies the resolve's output to the target; the depth-complexity mode then draws its heat map
// from the per-pixel counts over it.
void HybridRenderer::presentResolved(const VisualState& state, GLuint framebuffer, glm::ivec2 size) {
  gl_->glBlitNamedFramebuffer(resolvedFramebuffer_, framebuffer, 0, 0, size.x, size.y, 0, 0, size.x, size.y,
                              GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl_->glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  gl_->glViewport(0, 0, size.x, size.y);
  gl_->glDisable(GL_DEPTH_TEST);
  gl_->glDisable(GL_BLEND);
  gl_->glBindVertexArray(emptyVertexArray_);
  if (state.renderMode == RenderMode::DepthComplexity) {
    // Bound again: another renderer in the same context may have used the units since.
    gl_->glBindImageTexture(1, counts_, 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
    gl_->glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, listStatistics_);
    heatProgram_->set("uBackground", state.background);
    heatProgram_->use();
    gl_->glDrawArrays(GL_TRIANGLES, 0, 3);
  }
}

void HybridRenderer::collectStatistics(bool listsRan) {
  gl_->glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
  GLuint values[3] = {0, 0, 0};
  gl_->glGetNamedBufferSubData(listStatistics_, 0, sizeof values, values);
  statistics_.maxListLength = values[0];
  statistics_.pixelsPastLayerLimit = values[2];
  statistics_.meanListLength =
      values[1] > 0 ? static_cast<double>(statistics_.fragments) / values[1] : 0.0;
  // Passes skipped this frame cost nothing; their queries hold an older frame's time.
  statistics_.depthPassMs = listsRan ? elapsedMs(*gl_, timers_[0], timers_[1]) : 0.0;
  statistics_.listPassMs = listsRan ? elapsedMs(*gl_, timers_[1], timers_[2]) : 0.0;
  statistics_.resolvePassMs = elapsedMs(*gl_, timers_[3], timers_[4]);
  statistics_.totalGpuMs = statistics_.depthPassMs + statistics_.listPassMs + statistics_.resolvePassMs;
}

}  // namespace diaphane::render

