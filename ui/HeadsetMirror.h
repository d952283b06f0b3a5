#pragma once
// The headset session of the 3D view (built with DIAPHANE_WITH_OPENXR only): drives an
// xr::OpenXrSession in the view's GL context with the view's own hybrid renderer, and mirrors
// the eyes into the desktop view.
// - At the first frame the case is placed in front of the head as the desktop camera shows it
//   (HeadsetScene); each eye is then rendered with its own view and projection, so transparency
//   stays exact in the headset.
// - headCamera() is the head pose as a desktop camera: the desktop view follows the head.
// - The mirror shows the left eye, or both side by side, letterboxed into the view.
// Failures throw xr::XrFailure (construction and frame()).
#include <QOpenGLFunctions_4_5_Core>
#include <QString>
#include <glm/glm.hpp>
#include <memory>
#include <optional>

#include "FrameStatistics.h"
#include "model/Camera.h"
#include "model/HeadsetScene.h"

namespace diaphane {
class Case;
}

namespace diaphane::render {
class HybridRenderer;
}

namespace diaphane::xr {
class OpenXrSession;
}

namespace diaphane::ui {

class HeadsetMirror {
 public:
  explicit HeadsetMirror(QOpenGLFunctions_4_5_Core& gl);
  ~HeadsetMirror();
  HeadsetMirror(const HeadsetMirror&) = delete;
  HeadsetMirror& operator=(const HeadsetMirror&) = delete;

  // One headset frame of `shownCase`; `desktop` places the case at the first frame. True when
  // the runtime asked for a frame and got one.
  bool frame(render::HybridRenderer& renderer, const Case& shownCase, const Camera& desktop);
  // The last eyes into `framebuffer` of `size` (cleared first): the left one, or both.
  void mirror(GLuint framebuffer, glm::ivec2 size, bool bothEyes);
  // The head of the last frame as a desktop camera; empty before the first frame.
  [[nodiscard]] std::optional<Camera> headCamera(double viewAngleDegrees) const;
  void requestEnd();
  [[nodiscard]] bool ended() const;
  [[nodiscard]] QString runtimeName() const;
  // The statistics of the last eye rendered.
  [[nodiscard]] const render::FrameStatistics& statistics() const { return statistics_; }

 private:
  QOpenGLFunctions_4_5_Core& gl_;
  std::unique_ptr<xr::OpenXrSession> session_;
  std::optional<HeadsetScene> scene_;
  bool framed_ = false;
  render::FrameStatistics statistics_;
};

}  // namespace diaphane::ui
