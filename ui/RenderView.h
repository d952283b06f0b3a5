#pragma once
// The 3D view: the hybrid renderer in a QOpenGLWidget (OpenGL 4.5 core).
// - Left drag orbits about the focal point, right or middle drag (or Shift + left) pans, the
//   wheel zooms; the view passes the pixels and steps to core's CameraController, which does the
//   maths. Each drag, and each run of wheel steps, is reported as one camera edit, which the
//   window makes undoable; undo comes back through showCamera().
// - A left click (no drag) picks the nearest drawn segment under the cursor; a right click on a
//   segment offers to hide it.
// - While the user interacts the frame is rendered at half resolution and scaled up, so that the
//   view follows the mouse on software GL; the full frame follows when the interaction stops.
// - It renders only when asked (update()), that is when something it shows has changed.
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
#include "model/RegionOfInterest.h"
#include "render/FrameStatistics.h"
#include "render/RendererSettings.h"
#include "render/StereoMode.h"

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

  [[nodiscard]] const render::FrameStatistics& statistics() const { return statistics_; }
  [[nodiscard]] const render::RendererSettings& rendererSettings() const { return settings_; }
  // The size the last frame was rendered at: half the view's while the user interacts.
  [[nodiscard]] glm::ivec2 lastFrameSize() const { return lastFrameSize_; }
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
  void frameRendered(const diaphane::render::FrameStatistics& statistics);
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
  void renderScaled(glm::ivec2 fullSize, int divisor);
  void renderFrame(GLuint framebuffer, glm::ivec2 size);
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
  std::unique_ptr<render::OffscreenFramebuffer> interactiveTarget_;
  std::unique_ptr<render::StereoCompositor> stereo_;  // made at the first stereo frame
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
  QTimer wheelTimer_;  // the wheel run ends, and the full frame follows, when it fires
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
