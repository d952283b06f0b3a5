#include "render/HybridRenderer.h"

#include <QOpenGLContext>
#include <QOpenGLVersionFunctionsFactory>
#include <algorithm>
#include <array>
#include <stdexcept>

#include "render/ClassificationTable.h"
#include "render/FragmentListPass.h"
#include "render/FrameCache.h"
#include "render/FrameTargets.h"
#include "render/GlStateScope.h"
#include "render/GpuMemoryCheck.h"
#include "render/GpuScene.h"
#include "render/ListCache.h"
#include "render/OpaqueSurfacePass.h"
#include "render/PassTimestamps.h"
#include "render/RenderFrame.h"
#include "render/ResolvePass.h"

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
  lists_->setChunkBytes(nodeChunkBytes());
  lists_->setBudgetBytes(settings_.nodeBudgetBytes);
}

HybridRenderer::~HybridRenderer() = default;

bool HybridRenderer::setCase(const Case& shownCase) {
  const GlStateScope restoreState(*gl_);
  case_ = &shownCase;
  memory_->forgetFailure();
  lists_->forgetCase();
  memory_->discardPendingErrors();  // not the upload's
  const bool ok = scene_->upload(shownCase, volumeLimits());
  frameCache_->forget();      // a new case: nothing kept applies
  classification_->forget();  // its bricks need classifying
  listCache_->forget();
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
  if (settings_.stepMm > 0.0) return settings_.stepMm;
  const glm::dvec3 spacing = scene_->hasVolume() ? scene_->spacing() : glm::dvec3(1.0);
  return 0.5 * std::min({spacing.x, spacing.y, spacing.z});
}

void HybridRenderer::render(const VisualState& state, const glm::dmat4& view,
                            const glm::dmat4& projection, GLuint framebuffer, glm::ivec2 size) {
  const GlStateScope restoreState(*gl_);
  if (settings_.reuseUnchangedFrames &&
      frameCache_->matches(state, view, projection, size, settings_)) {
    presentKeptFrame(state, framebuffer, size);
    return;
  }
  frameCache_->forget();  // kept only once this frame has completed
  beginFrame();
  if (!targets_->ensure(size)) {
    skipFrame(state, framebuffer);
    return;
  }
  classification_->update(state, *scene_);
  const glm::dmat4 viewProjection = projection * view;
  const RenderFrame frame{state, size, glm::mat4(viewProjection),
                          glm::mat4(glm::inverse(viewProjection)),
                          state.renderMode != RenderMode::DepthComplexity};
  renderPasses(frame, framebuffer);
  endFrame();
  frameCache_->remember(state, view, projection, size, settings_);
}

// Nothing the frame depends on changed: the kept result (and, for the heat map, the kept
// counts) give the same pixels without running a pass.
void HybridRenderer::presentKeptFrame(const VisualState& state, GLuint framebuffer,
                                      glm::ivec2 size) {
  discardEarlierErrors();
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
  const std::array<GLfloat, 4> background{state.background.r, state.background.g,
                                          state.background.b, 1.0F};
  gl_->glClearNamedFramebufferfv(framebuffer, GL_COLOR, 0, background.data());
  statistics_.frameSkipped = true;
  endFrame();
}

void HybridRenderer::renderPasses(const RenderFrame& frame, GLuint framebuffer) {
  const std::vector<std::size_t> drawn = drawnSegments(frame.state);
  statistics_.segmentsDrawn = drawn.size();
  const bool surfacesOnly = drawsOpaqueSurfacesOnly(frame, drawn);
  statistics_.opaqueSurfacesOnly = surfacesOnly;
  const bool useLists = !drawn.empty() && !surfacesOnly;
  if (surfacesOnly) surfaces_->draw(frame, drawn, *scene_, *targets_, *timestamps_);
  const bool listsRan = useLists && provideLists(frame, drawn);
  resolve(frame, framebuffer, useLists, surfacesOnly);
  collectPassStatistics(listsRan || surfacesOnly, frame.size);
}

bool HybridRenderer::provideLists(const RenderFrame& frame, const std::vector<std::size_t>& drawn) {
  ListCache::Inputs inputs = ListCache::inputsOf(frame, drawn, settings_);
  if (settings_.reuseUnchangedLists && listCache_->restore(inputs, statistics_)) return false;
  listCache_->forget();
  lists_->build(frame, drawn, *scene_, *targets_, *timestamps_, statistics_);
  listCache_->remember(std::move(inputs), statistics_);
  return true;
}

void HybridRenderer::resolve(const RenderFrame& frame, GLuint framebuffer, bool useLists,
                             bool opaqueSurfaces) {
  ResolvePass::Inputs inputs;
  inputs.variant = {settings_.paperVariant, settings_.localSortCapacity > 0
                                                ? settings_.localSortCapacity
                                                : ResolvePass::kDefaultLocalSort};
  inputs.useLists = useLists;
  inputs.opaqueSurfaces = opaqueSurfaces;
  inputs.marchVolume =
      scene_->hasVolume() && usesVolume(frame.state.renderMode) &&
      !(settings_.skipTransparentVolume && classification_->transparentEverywhere());
  // Maximum intensity reads every sample; its table never marks a brick empty anyway.
  inputs.skipEmptyBricks = inputs.marchVolume && settings_.skipEmptyBricks &&
                           frame.state.renderMode != RenderMode::MaximumIntensity;
  inputs.stepMm = static_cast<float>(stepMm());
  inputs.jitter = settings_.jitter;
  inputs.jitterSeed = settings_.jitterSeed;
  inputs.earlyStop = settings_.earlyStop;
  statistics_.localSortCapacity = inputs.variant.localSortCapacity;
  statistics_.volumeMarched = inputs.marchVolume;
  statistics_.sampledBrickFraction =
      inputs.skipEmptyBricks ? scene_->contributingBrickFraction() : 1.0;
  resolve_->run(frame, inputs, *scene_, *classification_, lists_->nodes(), *targets_, framebuffer,
                *timestamps_);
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
    if (!look.visible || look.opacity <= 0.0F || range.indexCount == 0) continue;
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

void HybridRenderer::beginFrame() {
  statistics_ = FrameStatistics{};
  discardEarlierErrors();
}

// Errors raised before this frame are not its own.
void HybridRenderer::discardEarlierErrors() {
  memory_->discardPendingErrors();
  (void)memory_->takeOtherErrors();
}

void HybridRenderer::collectPassStatistics(bool meshPassRan, glm::ivec2 size) {
  const ResolvePass::ListFigures figures = resolve_->readListFigures();
  statistics_.maxListLength = figures.maxListLength;
  statistics_.pixelsPastLayerLimit = figures.pixelsPastLayerLimit;
  statistics_.meanListLength =
      figures.nonEmptyPixels > 0
          ? static_cast<double>(statistics_.fragments) / figures.nonEmptyPixels
          : 0.0;
  // Passes skipped this frame cost nothing; their queries hold an older frame's time.
  using Point = PassTimestamps::Point;
  statistics_.depthPassMs =
      meshPassRan ? timestamps_->elapsedMs(Point::kDepthPassStart, Point::kListPassStart) : 0.0;
  statistics_.listPassMs =
      meshPassRan ? timestamps_->elapsedMs(Point::kListPassStart, Point::kListPassEnd) : 0.0;
  statistics_.resolvePassMs = timestamps_->elapsedMs(Point::kResolveStart, Point::kResolveEnd);
  statistics_.totalGpuMs =
      statistics_.depthPassMs + statistics_.listPassMs + statistics_.resolvePassMs;
  statistics_.meshBytes = scene_->meshBytes();
  statistics_.textureBytes =
      scene_->textureBytes() + classification_->bytes() +
      std::uint64_t{12} * static_cast<std::uint64_t>(size.x) * static_cast<std::uint64_t>(size.y);
}

void HybridRenderer::endFrame() {
  statistics_.glErrors = memory_->takeOtherErrors();
  while (gl_->glGetError() != GL_NO_ERROR) ++statistics_.glErrors;
  statistics_.volumeResampled = scene_->resampling().has_value();
  statistics_.gpuMemoryFailure = memory_->latestFailure();
}

}  // namespace diaphane::render
