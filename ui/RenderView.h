#pragma once
// The 3D view: the hybrid renderer in a QOpenGLWidget (OpenGL 4.5 core).
// - Left drag orbits about the focal point, right or middle drag (or Shift + left) pans, the
//   wheel zooms; the view passes the pixels and steps to core's CameraController, which does the
//   maths. Each drag, and each run of wheel steps, is reported as one camera edit, which the
//   window makes undoable; undo comes back through showCamera().
// - A left click (no drag) picks the nearest drawn segment under the cursor; a right click on a
//   segment offers to hide it.
// - No frame holds the window: frames are rendered in slices of a few milliseconds between turns
//   of the event loop (ProgressiveFrames). When what the view shows changes (drag, wheel, a
//   panel's slider, a resize), the next frame keeps to the frame budget, at the resolution and
//   step the cost of earlier frames allows, shown scaled up; better frames follow until the full
//   quality frame, which is the frame an uninterrupted render gives, byte for byte.
// - It renders only when something it shows has changed (update() asks it to look).
// - The linked crosshair of the slice views is drawn as a small 3D cross (CrosshairOverlay).
// - When the GPU cannot hold everything (a volume resampled to fit, an allocation refused) the
//   view says so in a label over the frame, and gpuWarningChanged() carries the same text.
// - Desktop stereo (setStereo): side by side or anaglyph, both eyes drawn by the same hybrid
//   renderer (render/StereoCompositor). Side by side, a click picks in the half it falls in, with
//   that eye's camera, and the crosshair is drawn in both halves; an anaglyph picks and draws the
//   crosshair with the mono camera between the eyes.
// - A headset session (startHeadset, with DIAPHANE_WITH_OPENXR) renders the case into the
//   headset with the view's renderer and mirrors it here; the head moves the view's camera, and
//   when the session ends the last head view becomes one undoable camera edit. The mouse does
//   not move the camera meanwhile.
// - The context asks for reset notification. When the context is destroyed (a new top-level
//   window) or reset by the driver, every GL resource is released and built again in the new
//   context, the case uploaded again, and the next frame is the same as before.
#include <QLabel>
#include <QOpenGLWidget>
#include <QPoint>
#include <QTimer>
#include <memory>
#include <optional>
#include <vector>

#include "model/Camera.h"
#include "model/FrameQuality.h"
#include "model/RegionOfInterest.h"
#include "render/FrameStatistics.h"
#include "render/RendererSettings.h"
#include "render/StereoMode.h"
#include "ui/ProgressiveFrames.h"
#include "util/Stopwatch.h"

namespace diaphane {
class Case;
}

namespace diaphane::reference {
class SegmentPicker;
}

namespace diaphane::render {
class HybridRenderer;
class OffscreenFramebuffer;
class StereoCompositor;
}  // namespace diaphane::render

namespace diaphane::ui {

class CrosshairOverlay;
class HeadsetMirror;

class RenderView : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit RenderView(QWidget* parent = nullptr);
  ~RenderView() override;

  // The case stays owned by the caller and must outlive the view or be replaced first.
  void setCase(const Case* shownCase);
  // What the view shows may have changed (the case's visual state, above all): the frames
  // follow, without repainting until a new frame is ready.
  void refresh();
  // Shows a camera of the visual state (after undo, redo or loading); empty frames the case.
  void showCamera(const std::optional<Camera>& camera);
  void setRendererSettings(const render::RendererSettings& settings);
  void setCrosshair(const glm::dvec3& patient);
  void setStereo(render::StereoMode mode, double interpupillaryMm);
  [[nodiscard]] render::StereoMode stereoMode() const { return stereoMode_; }
  [[nodiscard]] double interpupillaryMm() const { return interpupillaryMm_; }
  // Starts the headset session in this view's GL context: empty when it started, otherwise why
  // not. stopHeadset() asks the runtime to end it; headsetEnded() follows.
  QString startHeadset();
  void stopHeadset();
  [[nodiscard]] bool headsetActive() const { return headset_ != nullptr; }
  // The budget's quality level of the headset's frames (0 full); -1 without a session.
  [[nodiscard]] int headsetQualityLevel() const;
  // Reports a camera edit to a named view ("anterior", "left", ...) of the whole case; `label`
  // is the translated name for the history.
  void goToStandardView(const QString& name, const QString& label);

  // Of the frame shown.
  [[nodiscard]] const render::FrameStatistics& statistics() const { return statistics_; }
  [[nodiscard]] const render::RendererSettings& rendererSettings() const { return settings_; }
  // The size the frame shown was rendered at: smaller than the view's while the user interacts
  // and until the refinement reaches full quality.
  [[nodiscard]] glm::ivec2 lastFrameSize() const { return lastFrameSize_; }
  // The quality of the frame shown, and whether it is the full-quality frame of what the view
  // shows now (no better frame will follow until something changes).
  [[nodiscard]] FrameQuality shownQuality() const;
  [[nodiscard]] bool isConverged() const;
  // The frame budget of interactive frames (ProgressiveQuality::kDefaultBudgetMs by default).
  void setFrameBudget(double milliseconds);
  // Empty when the renderer works; otherwise why the view cannot draw.
  [[nodiscard]] QString rendererError() const { return error_; }
  // Empty when the GPU holds everything; otherwise what the view shows differently (translated).
  [[nodiscard]] QString gpuWarning() const { return gpuWarning_; }
  // Replaces the GL context with a new one, the way Qt does when the widget moves into another
  // top-level window; every GL resource is released and built again. The recovery after a reset.
  void recreateContext();
  // How many times the GL resources were built (the first context counts 1).
  [[nodiscard]] int glBuildCount() const { return glBuilds_; }
  [[nodiscard]] Camera camera() const { return camera_; }
  // The GL implementation (vendor, renderer, version), once the view has been shown.
  [[nodiscard]] QString openGlDescription() const { return glDescription_; }
  // The default camera for this viewport: the anterior view framing the case (in each half, side
  // by side).
  [[nodiscard]] Camera defaultCamera() const;
  [[nodiscard]] bool isInteracting() const {
    return dragFrom_.has_value() || wheelTimer_.isActive();
  }
  // Where a patient point appears in widget coordinates (for tests and overlays); side by side,
  // in the left eye's half.
  [[nodiscard]] std::optional<QPointF> toWidget(const glm::dvec3& patient) const;
  // The nearest drawn segment under a widget point, or -1.
  [[nodiscard]] int segmentAt(QPointF widgetPoint, glm::dvec3* point = nullptr);
  // Renders the current view off screen at `size` (full quality) for export.
  [[nodiscard]] QImage renderImage(QSize size);

 signals:
  // A new frame is shown. `inputsAtMs` is when what it shows was taken (Stopwatch::nowMs), so
  // the time from an input to the frame that shows it can be measured.
  void frameRendered(const diaphane::render::FrameStatistics& statistics);
  void frameShown(double inputsAtMs, bool converged);
  // The full-quality frame of what the view shows is on screen.
  void frameConverged();
  // A better frame is on its way: how far it has got (0 to 1), and the quality shown meanwhile.
  void refining(double progress, const diaphane::FrameQuality& shown);
  void cameraEdited(const diaphane::Camera& after, const QString& description, int editId,
                    int editSerial);
  // -1 when the click hit no segment.
  void segmentPicked(int segment, const glm::dvec3& point);
  void hideSegmentRequested(int segment);
  void gpuWarningChanged(const QString& warning);
  // The session ended: `error` says why when it failed, and is empty when it ended normally.
  void headsetEnded(const QString& error);
  // The headset's controllers: the ROI the hands hold (a new grab starts a new history entry),
  // a segment the pointer hid, and the undo button.
  void headsetRoiMoved(const diaphane::RegionOfInterest& roi, bool newGrab);
  void headsetHidSegment(int segment);
  void headsetUndoRequested();

 protected:
  void initializeGL() override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  enum class Drag { Orbit, Pan };
  // Where one camera's frame lies in the widget: the whole widget in mono, a half side by side.
  struct Viewport {
    glm::dmat4 viewProjection{1.0};
    QRectF rect;
  };

  void uploadIfNeeded();
  void advanceFrames();
  void reportRefinement();
  [[nodiscard]] ProgressiveFrames::Inputs frameInputs() const;
  [[nodiscard]] glm::ivec2 deviceSize() const;
  void paintHeadsetFrame(glm::ivec2 size);
  void endHeadset(const QString& error);
  void dropHeadset(const QString& why);
  [[nodiscard]] std::vector<Viewport> viewports() const;
  [[nodiscard]] static std::optional<QPointF> toViewport(const glm::dvec3& patient,
                                                         const Viewport& viewport);
  void placeCrosshair();
  void finishClick(QMouseEvent* event);
  void showSegmentMenu(int segment, QPoint globalPosition);
  [[nodiscard]] glm::dmat4 viewProjection(double aspect) const;
  [[nodiscard]] double aspect() const;
  [[nodiscard]] double framingAspect() const;
  void releaseGl();
  void buildGl();
  void recoverFromReset();
  void updateGpuWarning();
  [[nodiscard]] QString describeGpuLimits() const;

  const Case* case_ = nullptr;
  bool uploaded_ = false;
  std::unique_ptr<render::HybridRenderer> renderer_;
  std::unique_ptr<ProgressiveFrames> frames_;
  QTimer frameTimer_;  // runs the next slice of the frames
  Stopwatch refinementReport_;
  std::unique_ptr<HeadsetMirror> headset_;
  QTimer headsetTimer_;  // asks for the next headset frame; the runtime's xrWaitFrame paces it
  render::StereoMode stereoMode_ = render::StereoMode::Off;
  double interpupillaryMm_ = 0.0;
  std::unique_ptr<reference::SegmentPicker> picker_;  // built at the first click
  render::RendererSettings settings_;
  render::FrameStatistics statistics_;
  glm::ivec2 lastFrameSize_{0};
  Camera camera_;
  bool followsDefault_ = true;  // no saved camera: frame the case for the current size
  std::optional<QPoint> dragFrom_;
  QPoint pressedAt_;
  Drag drag_ = Drag::Orbit;
  bool dragged_ = false;
  int editSerial_ = 0;
  QTimer wheelTimer_;  // the wheel run (one history entry) ends when it fires
  std::optional<glm::dvec3> crosshair_;
  CrosshairOverlay* overlay_ = nullptr;
  QString error_;
  QString glDescription_;
  QString gpuWarning_;
  QLabel* warningLabel_ = nullptr;
  int glBuilds_ = 0;
  bool wasReset_ = false;  // the driver reset the context since the case was shown
};

}  // namespace diaphane::ui
