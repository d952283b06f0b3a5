#include "ui/ProgressiveFrames.h"

#include <algorithm>
#include <cmath>

#include "model/StereoRig.h"
#include "render/HybridRenderer.h"
#include "render/OffscreenFramebuffer.h"
#include "render/StereoCompositor.h"
#include "util/Stopwatch.h"

namespace diaphane::ui {
namespace {

bool sameBounds(const Bounds& a, const Bounds& b) {
  return a.empty == b.empty && a.min == b.min && a.max == b.max;
}

// A frame begun within this long of the last one shown follows it without idling.
constexpr double kFollowingFrameMs = 25.0;

std::uint64_t pixelsOf(glm::ivec2 size) {
  return static_cast<std::uint64_t>(std::max(size.x, 1)) *
         static_cast<std::uint64_t>(std::max(size.y, 1));
}

glm::ivec2 scaled(glm::ivec2 size, double scale) {
  return glm::max(glm::ivec2(glm::round(glm::dvec2(size) * scale)), glm::ivec2(1));
}

}  // namespace

bool ProgressiveFrames::Inputs::operator==(const Inputs& other) const {
  return state == other.state && camera == other.camera && sameBounds(scene, other.scene) &&
         viewSize == other.viewSize && settings == other.settings && stereo == other.stereo &&
         interpupillaryMm == other.interpupillaryMm;
}

ProgressiveFrames::ProgressiveFrames(QOpenGLFunctions_4_5_Core& gl,
                                     render::HybridRenderer& renderer)
    : gl_(gl), renderer_(renderer) {}

ProgressiveFrames::~ProgressiveFrames() { drop(); }

ProgressiveFrames::Step ProgressiveFrames::advance(const Inputs& inputs, double sliceMs) {
  if (inProgress_ && !(inProgress_->inputs == inputs) && !inProgress_->interactive) drop();
  if (!inProgress_) {
    if (converged(inputs)) return Step::Idle;
    const Stopwatch starting;
    start(inputs);
    // Starting a frame can cost much of a slice (new targets, a new classification table): its
    // pieces wait for the next turn of the event loop then.
    if (starting.elapsedMs() > 0.5 * sliceMs) return Step::Working;
  }
  const bool done = inProgress_->inputs.stereo != render::StereoMode::Off
                        ? stereo_->advancePair(sliceMs)
                        : renderer_.advanceFrame(sliceMs);
  if (!done) return Step::Working;
  finish();
  return Step::Shown;
}

bool ProgressiveFrames::converged(const Inputs& inputs) const {
  return !inProgress_ && shownOrder_ && shownOrder_->inputs == inputs &&
         shownOrder_->quality.full();
}

void ProgressiveFrames::start(const Inputs& inputs) {
  Order order;
  order.inputs = inputs;
  order.inputsAtMs = Stopwatch::nowMs();
  const std::uint64_t viewPixels = pixelsOf(inputs.viewSize);
  order.interactive = !shownOrder_ || !(shownOrder_->inputs == inputs);
  order.quality = order.interactive
                      ? quality_.interactive(viewPixels, meshPassLikely(inputs), lastListPixels(),
                                             currentInteractiveQuality())
                      : quality_.refinement(shownOrder_->quality, viewPixels);
  order.size = scaled(inputs.viewSize, order.quality.resolutionScale);
  // Within a slice of the last frame shown: nothing idle lies between them.
  order.followsFrame = order.inputsAtMs - lastShownAtMs_ < 2.0 * kFollowingFrameMs;
  begin(std::move(order));
}

// The camera or the drawn segments changed since the last frame: its fragment lists cannot be
// kept.
bool ProgressiveFrames::meshPassLikely(const Inputs& inputs) const {
  const Order* last = inProgress_ ? &*inProgress_ : shownOrder_ ? &*shownOrder_ : nullptr;
  if (last == nullptr) return true;
  const VisualState& before = last->inputs.state;
  return !(last->inputs.camera == inputs.camera) || before.segments != inputs.state.segments ||
         !(before.roi == inputs.state.roi) || before.renderMode != inputs.state.renderMode ||
         last->inputs.viewSize != inputs.viewSize;
}

// The quality of the interaction going on: the frame shown was an interactive one.
std::optional<FrameQuality> ProgressiveFrames::currentInteractiveQuality() const {
  if (!shownOrder_ || !shownOrder_->interactive) return std::nullopt;
  return shownOrder_->quality;
}

// The size of the last frame begun: its lists are the ones kept.
std::uint64_t ProgressiveFrames::lastListPixels() const {
  const Order* last = inProgress_ ? &*inProgress_ : shownOrder_ ? &*shownOrder_ : nullptr;
  return last != nullptr ? pixelsOf(last->size) : 0;
}

render::RendererSettings ProgressiveFrames::settingsFor(const Order& order) const {
  render::RendererSettings settings = order.inputs.settings;
  if (order.quality.stepFactor != 1.0) {
    const double fullStep = settings.stepMm > 0.0 ? settings.stepMm : renderer_.automaticStepMm();
    settings.stepMm = fullStep * order.quality.stepFactor;
  }
  // The cheaper frames draw meshes at the level of detail whose surface lies within half a
  // pixel of the full mesh's; the full-quality frame keeps the view's own setting.
  if (!order.quality.full())
    settings.meshDetailPixels = std::max(settings.meshDetailPixels, kCheaperMeshDetailPixels);
  return settings;
}

void ProgressiveFrames::begin(Order order) {
  renderer_.setSettings(settingsFor(order));
  if (!drawing_ || drawing_->size() != order.size) {
    drawing_ = std::make_unique<render::OffscreenFramebuffer>(gl_, order.size);
  }
  const Inputs& inputs = order.inputs;
  if (inputs.stereo == render::StereoMode::Off) {
    const double aspect = static_cast<double>(order.size.x) / order.size.y;
    renderer_.beginFrame(inputs.state, inputs.camera.view(),
                         inputs.camera.projection(aspect, inputs.scene), drawing_->id(),
                         order.size);
  } else {
    if (!stereo_) stereo_ = std::make_unique<render::StereoCompositor>(gl_);
    const glm::ivec2 eye = render::StereoCompositor::eyeSize(inputs.stereo, order.size);
    const double eyeAspect = static_cast<double>(eye.x) / eye.y;
    const EyeView left =
        StereoRig::eye(inputs.camera, Eye::Left, inputs.interpupillaryMm, eyeAspect, inputs.scene);
    const EyeView right =
        StereoRig::eye(inputs.camera, Eye::Right, inputs.interpupillaryMm, eyeAspect, inputs.scene);
    stereo_->beginPair(renderer_, inputs.state, left, right, inputs.stereo, drawing_->id(),
                       order.size);
  }
  inProgress_ = std::move(order);
}

void ProgressiveFrames::finish() {
  const bool stereo = inProgress_->inputs.stereo != render::StereoMode::Off;
  statistics_ = stereo ? stereo_->statistics() : renderer_.statistics();
  const std::optional<double> meshMs =
      statistics_.meshWallMs > 0.0 ? std::optional<double>(statistics_.meshWallMs) : std::nullopt;
  if (!statistics_.reusedPreviousFrame) {
    quality_.record(inProgress_->quality, pixelsOf(inProgress_->size), meshMs,
                    statistics_.resolveWallMs);
    if (inProgress_->interactive && inProgress_->followsFrame) {
      quality_.recordOverhead(Stopwatch::nowMs() - inProgress_->inputsAtMs,
                              statistics_.meshWallMs + statistics_.resolveWallMs);
    }
  }
  lastShownAtMs_ = Stopwatch::nowMs();
  std::swap(shown_, drawing_);
  shownOrder_ = std::move(inProgress_);
  inProgress_.reset();
}

void ProgressiveFrames::present(GLuint framebuffer, glm::ivec2 size) const {
  if (!shown_) return;
  const glm::ivec2 from = shown_->size();
  const bool same = from == size;
  gl_.glBlitNamedFramebuffer(shown_->id(), framebuffer, 0, 0, from.x, from.y, 0, 0, size.x, size.y,
                             GL_COLOR_BUFFER_BIT, same ? GL_NEAREST : GL_LINEAR);
}

void ProgressiveFrames::drop() {
  if (!inProgress_) return;
  if (stereo_) stereo_->abandonPair();
  renderer_.abandonFrame();
  inProgress_.reset();
}

void ProgressiveFrames::reset() {
  drop();
  shown_.reset();
  shownOrder_.reset();
}

FrameQuality ProgressiveFrames::shownQuality() const {
  return shownOrder_ ? shownOrder_->quality : FrameQuality{};
}

glm::ivec2 ProgressiveFrames::shownSize() const { return shown_ ? shown_->size() : glm::ivec2(0); }

double ProgressiveFrames::shownInputsAtMs() const {
  return shownOrder_ ? shownOrder_->inputsAtMs : 0.0;
}

double ProgressiveFrames::progress() const {
  if (!inProgress_) return 1.0;
  return inProgress_->inputs.stereo != render::StereoMode::Off ? stereo_->pairProgress()
                                                               : renderer_.frameProgress();
}

}  // namespace diaphane::ui
