#include "ui/TransferFunctionEditor.h"

#include <QColorDialog>
#include <QKeyEvent>
#include <QLinearGradient>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

#include "ui/EditId.h"

namespace diaphane::ui {
namespace {

// Room around the plot so that points at the ends of the axes can still be grabbed.
constexpr double kMargin = 8.0;
constexpr double kPointRadius = 5.0;
constexpr double kGrabRadius = 7.0;
// Without a volume the axis covers the usual CT range.
constexpr double kDefaultLowHu = -1024.0;
constexpr double kDefaultHighHu = 3071.0;

QColor toQColor(const glm::vec4& rgba, float alpha) {
  return QColor::fromRgbF(std::clamp(rgba.r, 0.0F, 1.0F), std::clamp(rgba.g, 0.0F, 1.0F),
                          std::clamp(rgba.b, 0.0F, 1.0F), alpha);
}

// Opacity is kept to three decimals: finer steps are invisible and clutter the saved case.
float roundAlpha(double alpha) {
  return static_cast<float>(std::round(std::clamp(alpha, 0.0, 1.0) * 1000.0) / 1000.0);
}

}  // namespace

TransferFunctionEditor::TransferFunctionEditor(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("transferFunctionEditor"));
  setFocusPolicy(Qt::ClickFocus);  // for Delete on the selected point
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  setToolTip(
      tr("Drag a point to move it, click to add one, right-click or Delete to remove it, "
         "double-click to change its colour."));
}

void TransferFunctionEditor::setHistogram(const ValueHistogram& histogram) {
  histogram_ = histogram;
  updateRange();
  update();
}

void TransferFunctionEditor::setTransferFunction(const TransferFunction& function) {
  function_ = function;
  const int count = static_cast<int>(function_.points.size());
  if (selected_ >= count) selected_ = -1;
  if (dragged_ >= count) dragged_ = -1;
  // The axis stays put during a drag (the drag is clamped to it), so the point stays under the
  // cursor.
  if (dragged_ < 0) updateRange();
  update();
}

void TransferFunctionEditor::updateRange() {
  lowHu_ = histogram_.empty() ? kDefaultLowHu : histogram_.minimumValue();
  highHu_ = histogram_.empty() ? kDefaultHighHu : histogram_.maximumValue();
  for (const TransferFunctionPoint& point : function_.points) {
    lowHu_ = std::min(lowHu_, point.hu);
    highHu_ = std::max(highHu_, point.hu);
  }
  if (highHu_ <= lowHu_) highHu_ = lowHu_ + 1.0;
}

QPoint TransferFunctionEditor::pointPosition(int index) const {
  const TransferFunctionPoint& point = function_.points.at(static_cast<std::size_t>(index));
  return toWidget(point.hu, point.rgba.a).toPoint();
}

QPoint TransferFunctionEditor::positionOf(double hu, double alpha) const {
  return toWidget(hu, alpha).toPoint();
}

QRectF TransferFunctionEditor::plotRect() const {
  return QRectF(rect()).adjusted(kMargin, kMargin, -kMargin, -kMargin);
}

QPointF TransferFunctionEditor::toWidget(double hu, double alpha) const {
  const QRectF plot = plotRect();
  return {plot.left() + (hu - lowHu_) / (highHu_ - lowHu_) * plot.width(),
          plot.bottom() - alpha * plot.height()};
}

double TransferFunctionEditor::huAt(double x) const {
  const QRectF plot = plotRect();
  return lowHu_ + (x - plot.left()) / std::max(1.0, plot.width()) * (highHu_ - lowHu_);
}

double TransferFunctionEditor::alphaAt(double y) const {
  const QRectF plot = plotRect();
  return (plot.bottom() - y) / std::max(1.0, plot.height());
}

// The nearest point within grab distance; later points win ties, so of two points on the same
// spot the one drawn on top is taken.
int TransferFunctionEditor::pointAt(const QPoint& position) const {
  int found = -1;
  double best = kGrabRadius * kGrabRadius;
  for (int i = 0; i < static_cast<int>(function_.points.size()); ++i) {
    const QPointF offset = toWidget(function_.points[static_cast<std::size_t>(i)].hu,
                                    function_.points[static_cast<std::size_t>(i)].rgba.a) -
                           QPointF(position);
    const double distance = QPointF::dotProduct(offset, offset);
    if (distance <= best) {
      best = distance;
      found = i;
    }
  }
  return found;
}

glm::vec3 TransferFunctionEditor::colorAt(double hu) const {
  const auto& points = function_.points;
  if (points.empty()) return glm::vec3(1.0F);
  const auto next =
      std::find_if(points.begin(), points.end(),
                   [hu](const TransferFunctionPoint& point) { return point.hu >= hu; });
  if (next == points.begin()) return glm::vec3(points.front().rgba);
  if (next == points.end()) return glm::vec3(points.back().rgba);
  const TransferFunctionPoint& before = *(next - 1);
  const double span = next->hu - before.hu;
  const auto t = static_cast<float>(span > 0.0 ? (hu - before.hu) / span : 1.0);
  return glm::mix(glm::vec3(before.rgba), glm::vec3(next->rgba), t);
}

void TransferFunctionEditor::mousePressEvent(QMouseEvent* event) {
  const QPoint position = event->position().toPoint();
  const int hit = pointAt(position);
  if (event->button() == Qt::RightButton) {
    if (hit >= 0) removePoint(hit);
    return;
  }
  if (event->button() != Qt::LeftButton) return;
  if (hit < 0) {
    addPoint(position);
    return;
  }
  selected_ = hit;
  dragged_ = hit;
  serial_ = EditId::nextEditSerial();  // a new drag is a new history entry
  update();
}

void TransferFunctionEditor::mouseMoveEvent(QMouseEvent* event) {
  if (dragged_ >= 0) dragTo(event->position().toPoint());
}

void TransferFunctionEditor::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) dragged_ = -1;
  updateRange();
  update();
}

void TransferFunctionEditor::mouseDoubleClickEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  // The first click of the pair already selected (or added) the point under the cursor.
  const int hit = pointAt(event->position().toPoint());
  if (hit >= 0) chooseColor(hit);
}

void TransferFunctionEditor::keyPressEvent(QKeyEvent* event) {
  if ((event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) && selected_ >= 0) {
    removePoint(selected_);
    return;
  }
  QWidget::keyPressEvent(event);
}

void TransferFunctionEditor::dragTo(const QPoint& position) {
  auto& points = function_.points;
  const auto index = static_cast<std::size_t>(dragged_);
  // Clamping between the neighbours keeps the points sorted and the dragged one's index stable.
  const double lowest = index == 0 ? lowHu_ : points[index - 1].hu;
  const double highest = index + 1 == points.size() ? highHu_ : points[index + 1].hu;
  TransferFunctionPoint moved = points[index];
  moved.hu = std::clamp(std::round(huAt(position.x())), lowest, highest);
  moved.rgba.a = roundAlpha(alphaAt(position.y()));
  if (moved == points[index]) return;
  points[index] = moved;
  emitEdit(tr("Transfer function point"), EditId::kTransferPointDrag);
}

void TransferFunctionEditor::addPoint(const QPoint& position) {
  TransferFunctionPoint point;
  point.hu = std::clamp(std::round(huAt(position.x())), lowHu_, highHu_);
  point.rgba = glm::vec4(colorAt(point.hu), roundAlpha(alphaAt(position.y())));
  auto& points = function_.points;
  const auto at =
      std::upper_bound(points.begin(), points.end(), point.hu,
                       [](double hu, const TransferFunctionPoint& other) { return hu < other.hu; });
  selected_ = static_cast<int>(at - points.begin());
  points.insert(at, point);
  emitEdit(tr("Add transfer function point"), EditId::kNone);
}

void TransferFunctionEditor::removePoint(int index) {
  auto& points = function_.points;
  // Fewer than two points is no longer a function one can shape.
  if (points.size() <= 2 || index < 0 || index >= static_cast<int>(points.size())) return;
  points.erase(points.begin() + index);
  selected_ = -1;
  dragged_ = -1;
  emitEdit(tr("Remove transfer function point"), EditId::kNone);
}

void TransferFunctionEditor::chooseColor(int index) {
  const glm::vec4& rgba = function_.points.at(static_cast<std::size_t>(index)).rgba;
  const QColor chosen = QColorDialog::getColor(toQColor(rgba, 1.0F), this, tr("Point colour"));
  if (chosen.isValid()) setPointColor(index, chosen);
}

void TransferFunctionEditor::setPointColor(int index, const QColor& color) {
  if (!color.isValid() || index < 0 || index >= static_cast<int>(function_.points.size())) return;
  glm::vec4& rgba = function_.points[static_cast<std::size_t>(index)].rgba;
  const glm::vec4 recoloured(color.redF(), color.greenF(), color.blueF(), rgba.a);
  if (recoloured == rgba) return;
  rgba = recoloured;
  selected_ = index;
  serial_ = EditId::nextEditSerial();  // each colour choice is its own history entry
  emitEdit(tr("Transfer function point colour"), EditId::kTransferPointColor);
}

void TransferFunctionEditor::emitEdit(const QString& description, int editId) {
  update();
  emit edited(function_, description, editId, serial_);
}

QSize TransferFunctionEditor::sizeHint() const { return {320, 160}; }

QSize TransferFunctionEditor::minimumSizeHint() const { return {160, 100}; }

void TransferFunctionEditor::paintEvent(QPaintEvent* /*event*/) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().base());
  if (!isEnabled()) painter.setOpacity(0.45);
  paintHistogram(painter);
  painter.setRenderHint(QPainter::Antialiasing);
  paintCurve(painter);
  paintPoints(painter);
  paintAxisLabels(painter);
}

void TransferFunctionEditor::paintHistogram(QPainter& painter) const {
  if (histogram_.empty()) return;
  const QRectF plot = plotRect();
  const QColor grey(150, 150, 150, 140);
  for (int bin = 0; bin < histogram_.binCount(); ++bin) {
    const double left = toWidget(histogram_.binLowerEdge(bin), 0.0).x();
    const double right = toWidget(histogram_.binLowerEdge(bin + 1), 0.0).x();
    const double height = histogram_.logHeight(bin) * plot.height();
    painter.fillRect(QRectF(left, plot.bottom() - height, std::max(1.0, right - left), height),
                     grey);
  }
}

// The curve, filled underneath with the colours it assigns, and held flat beyond the first and
// last point as the renderers do.
void TransferFunctionEditor::paintCurve(QPainter& painter) const {
  const auto& points = function_.points;
  if (points.empty()) return;
  const QRectF plot = plotRect();
  QPolygonF curve;
  curve << QPointF(plot.left(), toWidget(lowHu_, points.front().rgba.a).y());
  QGradientStops stops;
  for (const TransferFunctionPoint& point : points) {
    const QPointF at = toWidget(point.hu, point.rgba.a);
    curve << at;
    stops.append({std::clamp((at.x() - plot.left()) / std::max(1.0, plot.width()), 0.0, 1.0),
                  toQColor(point.rgba, 0.55F)});
  }
  curve << QPointF(plot.right(), toWidget(highHu_, points.back().rgba.a).y());
  QPainterPath fill;
  fill.addPolygon(curve);
  fill.lineTo(plot.bottomRight());
  fill.lineTo(plot.bottomLeft());
  fill.closeSubpath();
  QLinearGradient gradient(plot.left(), 0.0, plot.right(), 0.0);
  gradient.setStops(stops);
  painter.fillPath(fill, gradient);
  painter.setPen(QPen(palette().text().color(), 1.5));
  painter.drawPolyline(curve);
}

void TransferFunctionEditor::paintPoints(QPainter& painter) const {
  for (int i = 0; i < static_cast<int>(function_.points.size()); ++i) {
    const TransferFunctionPoint& point = function_.points[static_cast<std::size_t>(i)];
    const bool selected = i == selected_;
    painter.setPen(selected ? QPen(palette().highlight().color(), 2.5)
                            : QPen(palette().text().color(), 1.0));
    painter.setBrush(toQColor(point.rgba, 1.0F));
    const double radius = selected ? kPointRadius + 1.0 : kPointRadius;
    painter.drawEllipse(toWidget(point.hu, point.rgba.a), radius, radius);
  }
}

void TransferFunctionEditor::paintAxisLabels(QPainter& painter) const {
  const QRectF plot = plotRect();
  painter.setPen(palette().placeholderText().color());
  const QString low = tr("%1 HU").arg(lowHu_, 0, 'f', 0);
  const QString high = tr("%1 HU").arg(highHu_, 0, 'f', 0);
  painter.drawText(plot, Qt::AlignLeft | Qt::AlignBottom, low);
  painter.drawText(plot, Qt::AlignRight | Qt::AlignBottom, high);
  painter.drawText(plot, Qt::AlignLeft | Qt::AlignTop, tr("Opacity"));
}

}  // namespace diaphane::ui
