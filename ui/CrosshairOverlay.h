#pragma once
// A transparent child of the 3D view that draws the linked crosshair (three coloured arms, one
// per patient axis). Drawn as a widget over the GL view rather than with QPainter inside
// paintGL, which on Mesa left nothing on the screen after the renderer's own GL work. It takes no
// mouse events, and exports (which render off screen) never show it.
#include <QColor>
#include <QLineF>
#include <QWidget>
#include <utility>
#include <vector>

namespace diaphane::ui {

class CrosshairOverlay : public QWidget {
  Q_OBJECT
 public:
  explicit CrosshairOverlay(QWidget* parent);
  void setArms(std::vector<std::pair<QLineF, QColor>> arms);
  [[nodiscard]] const std::vector<std::pair<QLineF, QColor>>& arms() const { return arms_; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::vector<std::pair<QLineF, QColor>> arms_;
};

}  // namespace diaphane::ui
