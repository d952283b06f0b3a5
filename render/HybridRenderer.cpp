#include "render/HybridRenderer.h"

#include <QOpenGLContext>
#include <QOpenGLVersionFunctionsFactory>
#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>

#include "render/ClassificationTable.h"
#include "render/FragmentListPass.h"
#include "render/FrameCache.h"
#include "render/FrameTargets.h"
#include "render/GlStateScope.h"
#include "render/GpuMemoryCheck.h"
#include "render/GpuScene.h"
#include "render/ListCache.h"
#include "render/MeshLevelChoice.h"
#include "render/OpaqueSurfacePass.h"
#include "render/PassContext.h"
#include "render/PassTimestamps.h"
#include "render/PendingFrame.h"
#include "render/RenderFrame.h"
#include "render/ResolvePass.h"
#include "util/Stopwatch.h"

namespace diaphane::render {
namespace {

// nodes.glsl binds four node chunks, the counter and the list figures.
constexpr int kStorageBindingsNeeded = 6;

QOpenGLFunctions_4_5_Core& currentFunctions() {
  QOpenGLContext* context = QOpenGLContext::currentContext();
  if (context == nullptr) throw std::runtime_error("no current OpenGL context");
  auto* gl = QOpenGLVersionFunctionsFactory::get<QOpenGLFunctions_4_5_Core>(context);
  if (gl == nullptr) throw std::runtime_error("OpenGL 4.5 core functions are not available");
  return *gl;
}

bool sameVolumeLimits(const RendererSettings& a, const RendererSettings& b) {
  return a.max3dTextureSize == b.max3dTextureSize && a.volumeBudgetBytes == b.volumeBudgetBytes &&
         a.simulatedAllocationLimitBytes == b.simulatedAllocationLimitBytes;
}

}  // namespace

HybridRenderer::HybridRenderer() : gl_(&currentFunctions()), limits_(GlLimits::query(*gl_)) {
  if (limits_.maxShaderStorageBufferBindings < kStorageBindingsNeeded) {
    throw std::runtime_error("the GPU offers fewer than 6 shader storage bindings");
  }
  memory_ = std::make_unique<GpuMemoryCheck>(*gl_);
  scene_ = std::make_unique<GpuScene>(*gl_, *memory_);
  targets_ = std::make_unique<FrameTargets>(*gl_, *memory_);
  classification_ = std::make_unique<ClassificationTable>(*gl_);
  lists_ = std::make_unique<FragmentListPass>(*gl_, *memory_);
  surfaces_ = std::make_unique<OpaqueSurfacePass>(*gl_);
  resolve_ = std::make_unique<ResolvePass>(*gl_);
  timestamps_ = std::make_unique<PassTimestamps>(*gl_);
  frameCache_ = std::make_unique<FrameCache>();
  listCache_ = std::make_unique<ListCache>();
  surfaceCache_ = std::make_unique<ListCache>();
  lists_->setChunkBytes(nodeChunkBytes());
  lists_->setBudgetBytes(settings_.nodeBudgetBytes);
}

HybridRenderer::~HybridRenderer() = default;

bool HybridRenderer::setCase(const Case& shownCase) {
  const GlStateScope restoreState(*gl_);
  abandonFrame();
  case_ = &shownCase;
  memory_->forgetFailure();
  lists_->forgetCase();
  memory_->discardPendingErrors();  // not the upload's
  const bool ok = scene_->upload(shownCase, volumeLimits());
  frameCache_->forget();      // a new case: nothing kept applies
  classification_->forget();  // its bricks need classifying
  listCache_->forget();
  surfaceCache_->forget();
  return ok;
}

const std::string& HybridRenderer::sceneError() const { return scene_->error(); }

const std::optional<VolumeResampling>& HybridRenderer::volumeResampling() const {
  return scene_->resampling();
}

const std::optional<GpuAllocationFailure>& HybridRenderer::gpuMemoryFailure() const {
  return memory_->latestFailure();
}

bool HybridRenderer::contextWasReset() { return gl_->glGetGraphicsResetStatus() != GL_NO_ERROR; }

VolumeTextureLimits HybridRenderer::volumeLimits() const {
  const int gpu = std::max(1, limits_.max3dTextureSize);
  return {settings_.max3dTextureSize > 0 ? std::min(settings_.max3dTextureSize, gpu) : gpu,
          settings_.volumeBudgetBytes};
}

std::uint64_t HybridRenderer::nodeChunkBytes() const {
  const auto limit = static_cast<std::uint64_t>(limits_.maxShaderStorageBlockSize);
  return settings_.maxChunkBytes > 0 ? std::min(settings_.maxChunkBytes, limit) : limit;
}

void HybridRenderer::setSettings(const RendererSettings& settings) {
  if (!(settings == settings_)) abandonFrame();
  const bool chunkingChanged = settings.maxChunkBytes != settings_.maxChunkBytes;
  const bool volumeLimitsChanged = !sameVolumeLimits(settings, settings_);
  settings_ = settings;
  memory_->setSimulatedLimit(settings.simulatedAllocationLimitBytes);
  lists_->setBudgetBytes(settings.nodeBudgetBytes);
  if (chunkingChanged) {
    const GlStateScope restoreState(*gl_);
    lists_->setChunkBytes(nodeChunkBytes());
    listCache_->forget();  // a new node buffer holds no lists
  }
  if (volumeLimitsChanged && case_ != nullptr)
    (void)setCase(*case_);  // the error stays in sceneError()
}

double HybridRenderer::stepMm() const {
  return settings_.stepMm > 0.0 ? settings_.stepMm : automaticStepMm();
}

double HybridRenderer::automaticStepMm() const {
  const glm::dvec3 spacing = scene_->hasVolume() ? scene_->spacing() : glm::dvec3(1.0);
  return 0.5 * std::min({spacing.x, spacing.y, spacing.z});
}

void HybridRenderer::render(const VisualState& state, const glm::dmat4& view,
                            const glm::dmat4& projection, GLuint framebuffer, glm::ivec2 size) {
  beginFrame(state, view, projection, framebuffer, size);
  while (!advanceFrame(std::numeric_limits<double>::infinity())) {}
}

void HybridRenderer::beginFrame(const VisualState& state, const glm::dmat4& view,
                                const glm::dmat4& projection, GLuint framebuffer, glm::ivec2 size) {
  const GlStateScope restoreState(*gl_);
  prepareContext();
  abandonFrame();
  if (!startFrame(state, view, projection, framebuffer, size)) return;
  collectErrors();
}

void HybridRenderer::abandonFrame() {
  if (!pending_) return;
  // Lists half built are no lists; lists built and half resolved are whole (the resolve leaves
  // them as it found them), and ListCache already holds them.
  if (pending_->building) pending_->buildingInto->forget();
  pending_.reset();
}

bool HybridRenderer::startFrame(const VisualState& state, const glm::dmat4& view,
                                const glm::dmat4& projection, GLuint framebuffer, glm::ivec2 size) {
  if (settings_.reuseUnchangedFrames &&
      frameCache_->matches(state, view, projection, size, settings_)) {
    presentKeptFrame(state, framebuffer, size);
    return false;
  }
  frameCache_->forget();  // kept only once this frame has completed
  statistics_ = FrameStatistics{};
  frameErrors_ = 0;
  discardEarlierErrors();
  if (!targets_->ensure(size)) {
    skipFrame(state, framebuffer);
    return false;
  }
  classification_->update(state, *scene_,
                          {settings_.preintegrated && !settings_.paperVariant, stepMm()});
  pending_ = std::make_unique<PendingFrame>(state, view, projection, framebuffer, size);
  timestamps_->startFrame();
  startMeshPass();
  return true;
}

// Nothing the frame depends on changed: the kept result (and, for the heat map, the kept
// counts) give the same pixels without running a pass.
void HybridRenderer::presentKeptFrame(const VisualState& state, GLuint framebuffer,
                                      glm::ivec2 size) {
  discardEarlierErrors();
  frameErrors_ = 0;
  statistics_ = completed_;
  resolve_->present(state, *targets_, framebuffer, size);
  // The figures stay those of the kept frame; no pass ran.
  statistics_.reusedPreviousFrame = true;
  statistics_.depthPassMs = statistics_.listPassMs = statistics_.resolvePassMs =
      statistics_.totalGpuMs = 0.0;
  statistics_.attempts = 0;
  statistics_.volumeMarched = false;
  endFrame();
}

// What a frame shows when it cannot be rendered: the background alone.
void HybridRenderer::skipFrame(const VisualState& state, GLuint framebuffer) {
  listCache_->forget();  // their heads are gone with the targets
  surfaceCache_->forget();
  const std::array<GLfloat, 4> background{state.background.r, state.background.g,
                                          state.background.b, 1.0F};
  gl_->glClearNamedFramebufferfv(framebuffer, GL_COLOR, 0, background.data());
  statistics_.frameSkipped = true;
  endFrame();
}

void HybridRenderer::startMeshPass() {
  PendingFrame& pending = *pending_;
  pending.drawn = drawnSegments(pending.state);
  chooseMeshLevels();
  pending.opaqueSurfaces = drawsOpaqueSurfacesOnly(pending.frame, pending.drawn);
  statistics_.opaqueSurfacesOnly = pending.opaqueSurfaces;
  pending.useLists = !pending.drawn.empty() && !pending.opaqueSurfaces;
  if (pending.opaqueSurfaces || pending.useLists) {
    ListCache& cache = pending.opaqueSurfaces ? *surfaceCache_ : *listCache_;
    ListCache::Inputs inputs = ListCache::inputsOf(pending.frame, pending.drawn, settings_);
    if (!(settings_.reuseUnchangedLists && cache.restore(inputs, statistics_))) {
      cache.forget();
      const PassContext pass{pending.frame, *scene_, *targets_, *timestamps_};
      if (pending.opaqueSurfaces)
        surfaces_->begin(pass, pending.drawn);
      else
        lists_->begin(pending.frame, pending.drawn);
      pending.building = std::move(inputs);
      pending.buildingInto = &cache;
      pending.meshPassRuns = true;
      return;
    }
  }
  startResolve();
}

void HybridRenderer::chooseMeshLevels() {
  PendingFrame& pending = *pending_;
  pending.frame.levels =
      MeshLevelChoice::choose(scene_->segments(), pending.drawn, pending.view, pending.projection,
                              pending.frame.size, settings_.meshDetailPixels);
  statistics_.segmentsDrawn = pending.drawn.size();
  for (const std::size_t segment : pending.drawn) {
    const std::uint8_t level = pending.frame.levels[segment];
    statistics_.trianglesDrawn += scene_->triangleCount(segment, level);
    if (level > 0) ++statistics_.segmentsCoarser;
  }
}

void HybridRenderer::startResolve() {
  PendingFrame& pending = *pending_;
  const VisualState& state = pending.state;
  ResolvePass::Inputs inputs;
  inputs.useLists = pending.useLists;
  inputs.opaqueSurfaces = pending.opaqueSurfaces;
  inputs.marchVolume =
      scene_->hasVolume() && usesVolume(state.renderMode) &&
      !(settings_.skipTransparentVolume && classification_->transparentEverywhere());
  const bool composites = inputs.marchVolume && state.renderMode != RenderMode::MaximumIntensity;
  inputs.variant = {settings_.paperVariant,
                    settings_.localSortCapacity > 0 ? settings_.localSortCapacity
                                                    : ResolvePass::kDefaultLocalSort,
                    settings_.preintegrated && !settings_.paperVariant,
                    composites && state.gradientShading};
  // Maximum intensity reads every sample; its table never marks a brick empty anyway.
  inputs.skipEmptyBricks = inputs.marchVolume && settings_.skipEmptyBricks &&
                           state.renderMode != RenderMode::MaximumIntensity;
  inputs.stepMm = static_cast<float>(stepMm());
  inputs.jitter = settings_.jitter;
  inputs.jitterSeed = settings_.jitterSeed;
  inputs.earlyStop = settings_.earlyStop;
  statistics_.localSortCapacity = inputs.variant.localSortCapacity;
  statistics_.volumeMarched = inputs.marchVolume;
  statistics_.sampledBrickFraction =
      inputs.skipEmptyBricks ? scene_->contributingBrickFraction() : 1.0;
  resolve_->begin(inputs);
  pending.stage = PendingFrame::Stage::Resolve;
}

bool HybridRenderer::advanceFrame(double sliceMs) {
  if (!pending_) return true;
  const GlStateScope restoreState(*gl_);
  prepareContext();
  discardEarlierErrors();
  const Stopwatch slice;
  while (pending_->stage != PendingFrame::Stage::Done) {
    runStage(sliceMs - slice.elapsedMs());
    if (pending_->stage != PendingFrame::Stage::Done && slice.elapsedMs() >= sliceMs) {
      collectErrors();
      return false;
    }
  }
  pending_.reset();
  return true;
}

void HybridRenderer::runStage(double sliceMs) {
  const PendingFrame::Stage stage = pending_->stage;
  const Stopwatch watch;
  advanceStage(sliceMs);
  const double wallMs = watch.elapsedMs();
  if (stage == PendingFrame::Stage::Meshes)
    statistics_.meshWallMs += wallMs;
  else
    statistics_.resolveWallMs += wallMs;
  if (stage == PendingFrame::Stage::Present) finishFrame();
}

void HybridRenderer::advanceStage(double sliceMs) {
  PendingFrame& pending = *pending_;
  const PassContext pass{pending.frame, *scene_, *targets_, *timestamps_};
  switch (pending.stage) {
    case PendingFrame::Stage::Meshes: {
      const bool drawn = pending.opaqueSurfaces ? surfaces_->advance(pass, sliceMs)
                                                : lists_->advance(pass, sliceMs, statistics_);
      if (!drawn) return;
      if (pending.building)
        pending.buildingInto->remember(std::move(*pending.building), statistics_);
      pending.building.reset();
      startResolve();
      return;
    }
    case PendingFrame::Stage::Resolve: {
      const ResolvePass::Sources sources{*scene_, *classification_, lists_->nodes(), *targets_};
      if (resolve_->advance(pending.frame, sources, *timestamps_, sliceMs)) {
        pending.stage = PendingFrame::Stage::Present;
      }
      return;
    }
    case PendingFrame::Stage::Present: {
      timestamps_->begin(PassTimestamps::kResolvePass);
      resolve_->present(pending.state, *targets_, pending.framebuffer, pending.frame.size);
      timestamps_->end(PassTimestamps::kResolvePass);
      return;
    }
    case PendingFrame::Stage::Done: return;
  }
}

void HybridRenderer::finishFrame() {
  PendingFrame& pending = *pending_;
  collectPassStatistics(pending.frame.size);
  endFrame();
  frameCache_->remember(pending.state, pending.view, pending.projection, pending.frame.size,
                        settings_);
  pending.stage = PendingFrame::Stage::Done;
}

double HybridRenderer::frameProgress() const {
  if (!pending_) return 1.0;
  // The mesh pass and the resolve weighed by what they cost in a typical hybrid frame.
  constexpr double kMeshShare = 0.3;
  const double meshes = pending_->opaqueSurfaces ? surfaces_->progress() : lists_->progress();
  switch (pending_->stage) {
    case PendingFrame::Stage::Meshes: return kMeshShare * meshes;
    case PendingFrame::Stage::Resolve:
      return pending_->meshPassRuns ? kMeshShare + (1.0 - kMeshShare) * resolve_->progress()
                                    : resolve_->progress();
    case PendingFrame::Stage::Present:
    case PendingFrame::Stage::Done: return 1.0;
  }
  return 1.0;
}

std::vector<std::size_t> HybridRenderer::drawnSegments(const VisualState& state) const {
  std::vector<std::size_t> drawn;
  if (!usesMeshes(state.renderMode)) return drawn;
  std::vector<std::size_t> order = settings_.drawOrder;
  if (order.empty()) {
    for (std::size_t i = 0; i < scene_->segments().size(); ++i) order.push_back(i);
  }
  const RegionOfInterest& roi = state.roi;
  const bool clipping = settings_.skipMeshesOutsideRoi && roi.enabled && roi.clipMeshes;
  for (const std::size_t i : order) {
    if (i >= scene_->segments().size() || i >= state.segments.size()) continue;
    const SegmentAppearance& look = state.segments[i];
    const SegmentRange& range = scene_->segments()[i];
    if (!look.visible || look.opacity <= 0.0F || range.indexCount() == 0) continue;
    if (clipping && !roi.mayOverlap(range.bounds)) continue;  // every fragment would be discarded
    drawn.push_back(i);
  }
  return drawn;
}

// Every drawn segment opaque (and a mode with the pre-pass): the nearest fragment per pixel is
// all the resolve needs, and the depth test finds it without a list.
bool HybridRenderer::drawsOpaqueSurfacesOnly(const RenderFrame& frame,
                                             const std::vector<std::size_t>& drawn) const {
  if (!settings_.skipListsForOpaqueMeshes || !frame.depthPrePass || drawn.empty()) return false;
  return std::all_of(drawn.begin(), drawn.end(), [&](std::size_t segment) {
    return frame.state.segments[segment].opacity >= 1.0F;
  });
}

// Scissor and colour mask are left to the context's other users; every pass here clears and
// draws whole targets.
void HybridRenderer::prepareContext() {
  gl_->glDisable(GL_SCISSOR_TEST);
  gl_->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

// Errors raised outside this frame's pieces are not its own.
void HybridRenderer::discardEarlierErrors() {
  memory_->discardPendingErrors();
  (void)memory_->takeOtherErrors();
}

void HybridRenderer::collectErrors() {
  frameErrors_ += memory_->takeOtherErrors();
  while (gl_->glGetError() != GL_NO_ERROR) ++frameErrors_;
}

void HybridRenderer::collectPassStatistics(glm::ivec2 size) {
  const ResolvePass::ListFigures figures = resolve_->readListFigures();
  statistics_.maxListLength = figures.maxListLength;
  statistics_.pixelsPastLayerLimit = figures.pixelsPastLayerLimit;
  statistics_.meanListLength =
      figures.nonEmptyPixels > 0
          ? static_cast<double>(statistics_.fragments) / figures.nonEmptyPixels
          : 0.0;
  statistics_.depthPassMs = timestamps_->elapsedMs(PassTimestamps::kDepthPass);
  statistics_.listPassMs = timestamps_->elapsedMs(PassTimestamps::kListPass);
  statistics_.resolvePassMs = timestamps_->elapsedMs(PassTimestamps::kResolvePass);
  statistics_.totalGpuMs =
      statistics_.depthPassMs + statistics_.listPassMs + statistics_.resolvePassMs;
  statistics_.meshBytes = scene_->meshBytes();
  statistics_.textureBytes =
      scene_->textureBytes() + classification_->bytes() +
      std::uint64_t{12} * static_cast<std::uint64_t>(size.x) * static_cast<std::uint64_t>(size.y);
}

void HybridRenderer::endFrame() {
  collectErrors();
  statistics_.glErrors = frameErrors_;
  statistics_.volumeResampled = scene_->resampling().has_value();
  statistics_.gpuMemoryFailure = memory_->latestFailure();
  completed_ = statistics_;
}

}  // namespace diaphane::render
