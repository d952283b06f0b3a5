#include "HeadsetMirror.h"

#include <array>

#include "HybridRenderer.h"
#include "OffscreenFramebuffer.h"
#include "OpenXrSession.h"
#include "model/Case.h"

namespace diaphane::ui {
namespace {

// The largest rectangle of `content`'s aspect centred in `area` (x, y, width, height).
glm::ivec4 letterbox(glm::ivec2 content, glm::ivec4 area) {
  const double scale = std::min(static_cast<double>(area.z) / content.x, static_cast<double>(area.w) / content.y);
  const glm::ivec2 fitted(std::max(1, static_cast<int>(content.x * scale)), std::max(1, static_cast<int>(content.y * scale)));
  return {area.x + (area.z - fitted.x) / 2, area.y + (area.w - fitted.y) / 2, fitted.x, fitted.y};
}

}  // namespace

HeadsetMirror::HeadsetMirror(QOpenGLFunctions_4_5_Core& gl)
    : gl_(gl), session_(std::make_unique<xr::OpenXrSession>(gl)) {}

HeadsetMirror::~HeadsetMirror() = default;

bool HeadsetMirror::frame(render::HybridRenderer& renderer, const Case& shownCase, const Camera& desktop) {
  const Bounds scene = shownCase.sceneBounds();
  const bool rendered = session_->frame([&](const xr::HeadsetFrame& located, int eye, GLuint framebuffer, glm::ivec2 size) {
    if (!scene_) scene_ = HeadsetScene::placeInFront(desktop, located.head);
    const auto index = static_cast<std::size_t>(eye);
    const EyeView view = scene_->eye(located.eyes[index], located.fovs[index], scene);
    renderer.render(shownCase.visualState, view.view, view.projection, framebuffer, size);
    statistics_ = renderer.statistics();
  });
  framed_ = framed_ || rendered;
  return rendered;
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
    gl_.glBlitNamedFramebuffer(source->id(), framebuffer, 0, 0, source->size().x, source->size().y, to.x, to.y,
                               to.x + to.z, to.y + to.w, GL_COLOR_BUFFER_BIT, GL_LINEAR);
  }
}

std::optional<Camera> HeadsetMirror::headCamera(double viewAngleDegrees) const {
  if (!scene_ || !framed_) return std::nullopt;
  return scene_->headCamera(session_->lastFrame().head, viewAngleDegrees);
}

void HeadsetMirror::requestEnd() { session_->requestEnd(); }

bool HeadsetMirror::ended() const { return session_->ended(); }

QString HeadsetMirror::runtimeName() const { return QString::fromStdString(session_->runtimeName()); }

}  // namespace diaphane::ui
