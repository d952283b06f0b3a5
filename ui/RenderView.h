#pragma once
// The 3D view: the hybrid renderer in a QOpenGLWidget (OpenGL 4.5 core). Left drag orbits the
// camera about the scene centre, the wheel zooms. While dragging, frames are rendered at half
// resolution and scaled up, so that the view follows the mouse on software GL; the full frame
// follows on release. The case's visual state drives the image; nothing is uploaded again when
// it changes.
#include <QOpenGLWidget>
#include <QPoint>
#include <memory>
#include <optional>

#include "FrameStatistics.h"
#include "model/Camera.h"

namespace diaphane {
class Case;
}

namespace diaphane::render {
class HybridRenderer;
class OffscreenFramebuffer;
}  // namespace diaphane::render

namespace diaphane::ui {

class RenderView : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit RenderView(QWidget* parent = nullptr);
  ~RenderView() override;

  // The case stays owned by the caller and must outlive the view or be replaced first.
  void setCase(const Case* shownCase);
  [[nodiscard]] const render::FrameStatistics& statistics() const { return statistics_; }
  // Empty when the renderer works; otherwise why the view cannot draw.
  [[nodiscard]] QString rendererError() const { return error_; }
  [[nodiscard]] Camera camera() const { return camera_; }

 signals:
  void frameRendered(const diaphane::render::FrameStatistics& statistics);

 protected:
  void initializeGL() override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  void uploadIfNeeded();
  void resetCamera();
  void orbit(QPoint delta);
  void renderScaled(glm::ivec2 fullSize, int divisor);
  void releaseGl();

  const Case* case_ = nullptr;
  bool uploaded_ = false;
  std::unique_ptr<render::HybridRenderer> renderer_;
  std::unique_ptr<render::OffscreenFramebuffer> interactiveTarget_;
  render::FrameStatistics statistics_;
  Camera camera_;
  std::optional<QPoint> dragFrom_;
  QString error_;
};

}  // namespace diaphane::ui
