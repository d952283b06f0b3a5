#pragma once
// The headset session of the 3D view (built with DIAPHANE_WITH_OPENXR only): drives an
// xr::OpenXrSession in the view's GL context with the view's own hybrid renderer, and mirrors
// the eyes into the desktop view.
// - At the first frame the case is placed in front of the head as the desktop camera shows it
//   (HeadsetScene); each eye is then rendered with its own view and projection, so transparency
//   stays exact in the headset.
// - headCamera() is the head pose as a desktop camera: the desktop view follows the head.
// - Each eye has a frame-time budget, its share of the display period: over it, the next frames
//   are rendered at a lower cost (FrameBudget: a coarser step, then a lower resolution scaled up
//   to the eye's image), and full quality comes back when the frames fit again.
// - The mirror shows the left eye, or both side by side, letterboxed into the view.
// - The controllers, as in the paper's Fig. 7 (takeActions): a squeeze moves the ROI with the
//   hand, both squeezes resize it (RoiHandGesture); a trigger press hides the segment the
//   pointer is on (the same picking as a click in the 3D view); the undo button undoes. The view
//   turns them into the window's undoable edits.
// Failures throw xr::XrFailure (construction and frame()).
#include <QOpenGLFunctions_4_5_Core>
#include <QString>
#include <array>
#include <glm/glm.hpp>
#include <memory>
#include <optional>

#include "model/Camera.h"
#include "model/FrameBudget.h"
#include "model/HeadsetScene.h"
#include "model/RoiHandGesture.h"
#include "render/FrameStatistics.h"
#include "render/RendererSettings.h"
#include "ui/HeadsetActions.h"

namespace diaphane {
class Case;
}

namespace diaphane::render {
class HybridRenderer;
class OffscreenFramebuffer;
}  // namespace diaphane::render

namespace diaphane::reference {
class SegmentPicker;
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
  // `settings` are the view's; the budget changes only their step, for the headset's frames.
  bool frame(render::HybridRenderer& renderer, const render::RendererSettings& settings,
             const Case& shownCase, const Camera& desktop);
  // The last eyes into `framebuffer` of `size` (cleared first): the left one, or both.
  void mirror(GLuint framebuffer, glm::ivec2 size, bool bothEyes);
  // The head of the last frame as a desktop camera; empty before the first frame.
  [[nodiscard]] std::optional<Camera> headCamera(double viewAngleDegrees) const;
  // The controllers' requests of the last frame, once.
  [[nodiscard]] HeadsetActions takeActions(const Case& shownCase);
  void requestEnd();
  [[nodiscard]] bool ended() const;
  [[nodiscard]] bool running() const;
  [[nodiscard]] QString runtimeName() const;
  [[nodiscard]] const FrameBudget& budget() const { return budget_; }
  // The statistics of the last eye rendered.
  [[nodiscard]] const render::FrameStatistics& statistics() const { return statistics_; }

 private:
  // One eye at the budget's quality into `framebuffer` of `size`; its time in ms.
  double renderEye(render::HybridRenderer& renderer, const render::RendererSettings& settings,
                   double fullQualityStepMm, const Case& shownCase, const EyeView& view,
                   GLuint framebuffer, glm::ivec2 size);

  QOpenGLFunctions_4_5_Core& gl_;
  std::unique_ptr<xr::OpenXrSession> session_;
  std::optional<HeadsetScene> scene_;
  bool framed_ = false;
  bool rendered_ = false;  // the last frame() rendered, so its hands are new
  RoiHandGesture roiGesture_;
  std::array<bool, 2> selectWasDown_{false, false};
  std::array<bool, 2> undoWasDown_{false, false};
  std::unique_ptr<reference::SegmentPicker> picker_;
  FrameBudget budget_{5.0};
  std::unique_ptr<render::OffscreenFramebuffer> reduced_;  // an eye at a lower resolution
  render::FrameStatistics statistics_;
};

}  // namespace diaphane::ui
