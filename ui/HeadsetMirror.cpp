#include "ui/HeadsetMirror.h"

#include <QElapsedTimer>
#include <algorithm>
#include <array>

#include "model/Case.h"
#include "reference/SegmentPicker.h"
#include "render/HybridRenderer.h"
#include "render/OffscreenFramebuffer.h"
#include "xr/OpenXrSession.h"

namespace diaphane::ui {
namespace {

constexpr double kPointerReachMm = 3000.0;
constexpr double kBudgetShare = 0.8;

// The largest rectangle of `content`'s aspect centred in `area` (x, y, width, height).
glm::ivec4 letterbox(glm::ivec2 content, glm::ivec4 area) {
  const double scale =
      std::min(static_cast<double>(area.z) / content.x, static_cast<double>(area.w) / content.y);
  const glm::ivec2 fitted(std::max(1, static_cast<int>(content.x * scale)),
                          std::max(1, static_cast<int>(content.y * scale)));
  return {area.x + (area.z - fitted.x) / 2, area.y + (area.w - fitted.y) / 2, fitted.x, fitted.y};
}

}  // namespace

HeadsetMirror::HeadsetMirror(QOpenGLFunctions_4_5_Core& gl)
    : gl_(gl), session_(std::make_unique<xr::OpenXrSession>(gl)) {}

HeadsetMirror::~HeadsetMirror() = default;

bool HeadsetMirror::frame(render::HybridRenderer& renderer,
                          const render::RendererSettings& settings, const Case& shownCase,
                          const Camera& desktop) {
  const Bounds scene = shownCase.sceneBounds();
  double slowestEyeMs = 0.0;
  // The desktop's own settings again when the frame is done, or fails.
  struct RestoreSettings {
    render::HybridRenderer& renderer;
    const render::RendererSettings& settings;
    ~RestoreSettings() { renderer.setSettings(settings); }
  } restore{renderer, settings};
  renderer.setSettings(settings);
  const double fullQualityStepMm = renderer.stepMm();  // the view's step, or the automatic one
  const bool rendered = session_->frame(
      [&](const xr::HeadsetFrame& located, int eye, GLuint framebuffer, glm::ivec2 size) {
        if (!scene_) scene_ = HeadsetScene::placeInFront(desktop, located.head);
        const auto index = static_cast<std::size_t>(eye);
        const EyeView view = scene_->eye(located.eyes[index], located.fovs[index], scene);
        slowestEyeMs = std::max(slowestEyeMs, renderEye(renderer, settings, fullQualityStepMm,
                                                        shownCase, view, framebuffer, size));
      });
  if (rendered) {
    // Each eye's share of the display period, less a fifth for the copies and the compositor.
    if (session_->displayPeriodMs() > 0.0)
      budget_.setBudget(session_->displayPeriodMs() * kBudgetShare / 2.0);
    budget_.record(slowestEyeMs);
  }
  framed_ = framed_ || rendered;
  rendered_ = rendered;
  return rendered;
}

double HeadsetMirror::renderEye(render::HybridRenderer& renderer,
                                const render::RendererSettings& settings, double fullQualityStepMm,
                                const Case& shownCase, const EyeView& view, GLuint framebuffer,
                                glm::ivec2 size) {
  const FrameBudget::Quality quality = budget_.quality();
  render::RendererSettings cheaper = settings;
  cheaper.stepMm = fullQualityStepMm * quality.stepFactor;
  renderer.setSettings(cheaper);
  QElapsedTimer clock;
  clock.start();
  if (quality.resolutionScale >= 1.0) {
    renderer.render(shownCase.visualState, view.view, view.projection, framebuffer, size);
  } else {
    const glm::ivec2 reduced =
        glm::max(glm::ivec2(glm::dvec2(size) * quality.resolutionScale), glm::ivec2(1));
    if (!reduced_ || reduced_->size() != reduced)
      reduced_ = std::make_unique<render::OffscreenFramebuffer>(gl_, reduced);
    renderer.render(shownCase.visualState, view.view, view.projection, reduced_->id(), reduced);
    gl_.glBlitNamedFramebuffer(reduced_->id(), framebuffer, 0, 0, reduced.x, reduced.y, 0, 0,
                               size.x, size.y, GL_COLOR_BUFFER_BIT, GL_LINEAR);
  }
  statistics_ = renderer.statistics();
  // The GPU's own time where the timer queries give it; the time to submit otherwise.
  return statistics_.totalGpuMs > 0.0 ? statistics_.totalGpuMs
                                      : static_cast<double>(clock.nsecsElapsed()) / 1e6;
}

void HeadsetMirror::mirror(GLuint framebuffer, glm::ivec2 size, bool bothEyes) {
  const std::array<float, 4> background{0.0F, 0.0F, 0.0F, 1.0F};
  gl_.glClearNamedFramebufferfv(framebuffer, GL_COLOR, 0, background.data());
  const int eyes = bothEyes ? 2 : 1;
  for (int eye = 0; eye < eyes; ++eye) {
    render::OffscreenFramebuffer* source = session_->eyeFrame(eye);
    if (source == nullptr) continue;
    const int width = size.x / eyes;
    const glm::ivec4 to = letterbox(source->size(), {eye * width, 0, width, size.y});
    gl_.glBlitNamedFramebuffer(source->id(), framebuffer, 0, 0, source->size().x, source->size().y,
                               to.x, to.y, to.x + to.z, to.y + to.w, GL_COLOR_BUFFER_BIT,
                               GL_LINEAR);
  }
}

std::optional<Camera> HeadsetMirror::headCamera(double viewAngleDegrees) const {
  if (!scene_ || !framed_) return std::nullopt;
  return scene_->headCamera(session_->lastFrame().head, viewAngleDegrees);
}

HeadsetActions HeadsetMirror::takeActions(const Case& shownCase) {
  HeadsetActions actions;
  if (!rendered_ || !scene_) return actions;
  rendered_ = false;
  const std::array<HeadsetHand, 2>& hands = session_->lastFrame().hands;
  const bool wasGrabbing = roiGesture_.active();
  actions.roi = roiGesture_.update(*scene_, hands, shownCase.visualState.roi);
  actions.roiGrabStarted = actions.roi.has_value() && !wasGrabbing;
  for (std::size_t hand = 0; hand < 2; ++hand) {
    const bool select = hands[hand].tracked && hands[hand].select;
    if (select && !selectWasDown_[hand] && !shownCase.segments.empty()) {
      if (!picker_) picker_ = std::make_unique<reference::SegmentPicker>(shownCase);
      const auto hit =
          picker_->pickAlong(shownCase.visualState, scene_->patientPosition(hands[hand].aim),
                             scene_->patientForward(hands[hand].aim), kPointerReachMm);
      if (hit) actions.segmentToHide = static_cast<int>(hit->segment);
    }
    selectWasDown_[hand] = select;
    const bool undo = hands[hand].tracked && hands[hand].undo;
    actions.undo = actions.undo || (undo && !undoWasDown_[hand]);
    undoWasDown_[hand] = undo;
  }
  return actions;
}

void HeadsetMirror::requestEnd() { session_->requestEnd(); }

bool HeadsetMirror::ended() const { return session_->ended(); }

bool HeadsetMirror::running() const { return session_->running(); }

QString HeadsetMirror::runtimeName() const {
  return QString::fromStdString(session_->runtimeName());
}

}  // namespace diaphane::ui
