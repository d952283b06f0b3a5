#include "SliceView.h"

#include <QPainter>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "model/Case.h"

namespace diaphane::ui {

SliceView::SliceView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("sliceView"));
  setMinimumSize(256, 256);
  setAutoFillBackground(false);
}

void SliceView::setCase(const Case* shownCase) {
  case_ = shownCase;
  slice_ = sliceCount() / 2;
  rebuildImage();
}

void SliceView::refresh() { rebuildImage(); }

int SliceView::sliceCount() const {
  return case_ != nullptr && case_->volume ? case_->volume->dimensions().z : 0;
}

void SliceView::setSlice(int slice) {
  const int clamped = std::clamp(slice, 0, std::max(0, sliceCount() - 1));
  if (clamped == slice_) return;
  slice_ = clamped;
  rebuildImage();
  emit sliceChanged(slice_);
}

void SliceView::rebuildImage() {
  image_ = QImage();
  if (sliceCount() == 0) {
    update();
    return;
  }
  const Volume& volume = *case_->volume;
  const glm::ivec3 dims = volume.dimensions();
  const Windowing& window = case_->visualState.windowing;
  const double low = window.level - window.width / 2.0;
  const double scale = 255.0 / std::max(1.0, window.width);
  image_ = QImage(dims.x, dims.y, QImage::Format_Grayscale8);
  for (int j = 0; j < dims.y; ++j) {
    uchar* row = image_.scanLine(j);
    for (int i = 0; i < dims.x; ++i) {
      const double grey = (volume.at(i, j, slice_) - low) * scale;
      row[i] = static_cast<uchar>(std::clamp(grey, 0.0, 255.0));
    }
  }
  // Radiological convention: the patient's left on the screen's right (+x in LPS) and anterior
  // at the top (+y, posterior, downwards). Mirror the index axes that run the other way.
  const glm::dmat4& m = volume.indexToPatient();
  image_ = image_.mirrored(m[0][0] < 0.0, m[1][1] < 0.0);
  update();
}

void SliceView::paintEvent(QPaintEvent* /*event*/) {
  QPainter painter(this);
  painter.fillRect(rect(), Qt::black);
  if (image_.isNull()) return;
  const glm::dvec3 spacing = case_->volume->spacing();
  const double physicalWidth = image_.width() * spacing.x;
  const double physicalHeight = image_.height() * spacing.y;
  const double fit = std::min(width() / physicalWidth, height() / physicalHeight);
  const QSizeF shown(physicalWidth * fit, physicalHeight * fit);
  const QRectF target(QPointF((width() - shown.width()) / 2.0, (height() - shown.height()) / 2.0),
                      shown);
  painter.setRenderHint(QPainter::SmoothPixmapTransform);
  painter.drawImage(target, image_);
  painter.setPen(Qt::yellow);
  painter.drawText(rect().adjusted(8, 8, -8, -8), Qt::AlignLeft | Qt::AlignBottom,
                   tr("Slice %1 / %2").arg(slice_ + 1).arg(sliceCount()));
}

void SliceView::wheelEvent(QWheelEvent* event) {
  const int steps = event->angleDelta().y() / 120;
  if (steps != 0) setSlice(slice_ + steps);
  event->accept();
}

}  // namespace diaphane::ui
