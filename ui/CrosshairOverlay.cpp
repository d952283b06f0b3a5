#include "ui/CrosshairOverlay.h"

#include <QPainter>

namespace diaphane::ui {

CrosshairOverlay::CrosshairOverlay(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("crosshairOverlay"));
  setAttribute(Qt::WA_TransparentForMouseEvents);
  setAttribute(Qt::WA_NoSystemBackground);
  setAttribute(Qt::WA_TranslucentBackground);
}

void CrosshairOverlay::setArms(std::vector<std::pair<QLineF, QColor>> arms) {
  if (arms == arms_) return;
  arms_ = std::move(arms);
  update();
}

void CrosshairOverlay::paintEvent(QPaintEvent* /*event*/) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  for (const auto& [line, color] : arms_) {
    painter.setPen(QPen(color, 2.0));
    painter.drawLine(line);
  }
}

}  // namespace diaphane::ui
