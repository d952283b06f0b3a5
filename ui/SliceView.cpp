#include "ui/SliceView.h"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "geometry/SliceReformatter.h"
#include "model/Case.h"
#include "ui/EditId.h"

namespace diaphane::ui {

namespace {

constexpr double kMargin = 16.0;        // px kept free around the slice for the letters
constexpr double kCrosshairGap = 10.0;  // px left open around the crosshair point
constexpr double kHandleRadius = 4.0;   // px, drawn
constexpr double kHandleReach = 7.0;    // px, where a press still grabs a handle
constexpr int kMaxSlicePixels = 2048;   // per side: finer sampling would not show anyway

int dominantAxis(const glm::dvec3& v) {
  const glm::dvec3 a = glm::abs(v);
  if (a.x >= a.y && a.x >= a.z) return 0;
  return a.y >= a.z ? 1 : 2;
}

// The colour of the plane normal to a patient axis, as each view draws the other two planes:
// sagittal (x) yellow, coronal (y) green, axial (z) red.
QColor planeColour(int axis) {
  static const QColor kColours[] = {QColor(230, 200, 60), QColor(90, 200, 90), QColor(230, 80, 80)};
  return kColours[std::clamp(axis, 0, 2)];
}

// The slice positions across a box, for a case without a volume: one millimetre apart.
SliceRange rangeOfBox(const Bounds& box, const glm::dvec3& normal) {
  SliceRange range;
  if (box.empty) return range;
  range.first = INFINITY;
  range.last = -INFINITY;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 p((corner & 1) != 0 ? box.max.x : box.min.x,
                       (corner & 2) != 0 ? box.max.y : box.min.y,
                       (corner & 4) != 0 ? box.max.z : box.min.z);
    range.first = std::min(range.first, glm::dot(normal, p));
    range.last = std::max(range.last, glm::dot(normal, p));
  }
  range.step = 1.0;
  range.count = static_cast<int>(std::round(range.last - range.first)) + 1;
  return range;
}

QPointF toQt(const glm::dvec2& p) { return {p.x, p.y}; }

}  // namespace

SliceView::SliceView(SliceOrientation orientation, QWidget* parent)
    : QWidget(parent), plane_(orientation, glm::dvec3(0.0)) {
  setObjectName(QStringLiteral("sliceView") + QLatin1String(sliceOrientationName(orientation)));
  setMinimumSize(160, 160);
  setAutoFillBackground(false);
  setMouseTracking(true);  // for the readout under the cursor
}

SliceView::~SliceView() = default;

void SliceView::setCase(const Case* shownCase) {
  case_ = shownCase;
  volume_ = case_ != nullptr ? case_->volume : nullptr;
  reformatter_.reset();
  if (volume_ && volume_->voxelCount() > 0)
    reformatter_ = std::make_unique<SliceReformatter>(*volume_);
  outlines_.reset(case_);
  slice_ = SliceImage{};
  sliceAt_.reset();
  grey_ = QImage();
  greyWindow_.reset();
  drag_ = Drag::None;
  computeRange();
  if (reformatter_) {
    crosshair_ = volume_->toPatient((glm::dvec3(volume_->dimensions()) - 1.0) * 0.5);
  } else if (case_ != nullptr && !case_->sceneBounds().empty) {
    const Bounds scene = case_->sceneBounds();
    crosshair_ = (scene.min + scene.max) * 0.5;
  }
  placePlane();
  updateFit();
  update();
}

void SliceView::refresh() {
  // A new or removed segment changes the list the cached outlines belong to.
  if (case_ != nullptr && outlines_.size() != case_->segments.size()) outlines_.reset(case_);
  update();
}

void SliceView::computeRange() {
  range_ = SliceRange{};
  extent_ = PlaneRect{};
  if (reformatter_) {
    range_ = reformatter_->sliceRange(plane_.normal());
    extent_ = plane_.extent(reformatter_->volumeBox());
  } else if (case_ != nullptr) {
    const Bounds scene = case_->sceneBounds();
    range_ = rangeOfBox(scene, plane_.normal());
    extent_ = plane_.extent(scene);
  }
}

// Fits the extent into the widget, centred, one scale for both axes (the physical aspect).
void SliceView::updateFit() {
  if (extent_.empty()) {
    planeToWidget_ = QTransform();
    return;
  }
  const double available = std::min((width() - 2.0 * kMargin) / extent_.width(),
                                    (height() - 2.0 * kMargin) / extent_.height());
  const double scale = std::max(available, 1e-6);
  const glm::dvec2 centre = extent_.center();
  planeToWidget_ = QTransform(scale, 0.0, 0.0, scale, width() / 2.0 - centre.x * scale,
                              height() / 2.0 - centre.y * scale);
}

void SliceView::setCrosshair(const glm::dvec3& patient) {
  crosshair_ = patient;
  placePlane();
  update();
}

// The plane goes through the crosshair, moved to the nearest voxel plane inside the volume: what
// is drawn is then one slice of the data (not a blend of two), the one the overlay names, even
// when the crosshair lies between voxel planes or outside the volume.
void SliceView::placePlane() {
  plane_.passThrough(crosshair_);
  if (range_.count > 0) plane_.setPosition(range_.positionOf(range_.indexOf(plane_.position())));
}

void SliceView::setSelectedSegment(int index) {
  selectedSegment_ = index;
  update();
}

int SliceView::slice() const { return range_.indexOf(plane_.position()); }

void SliceView::setSlice(int slice) {
  if (range_.count <= 0) return;
  const int clamped = std::clamp(slice, 0, range_.count - 1);
  moveAlongNormal(range_.positionOf(clamped) - plane_.position());
}

void SliceView::moveAlongNormal(double distance) {
  if (range_.count <= 0) return;
  const double target = range_.clamp(plane_.position() + distance);
  const double moved = target - plane_.position();
  if (std::abs(moved) < 1e-9) return;
  crosshair_ += plane_.normal() * moved;
  placePlane();
  update();
  emit crosshairChanged(crosshair_);
}

QString SliceView::edgeLetter(Qt::Edge edge) const {
  switch (edge) {
    case Qt::LeftEdge: return QString::fromStdString(plane_.edgeLetter(ScreenEdge::Left));
    case Qt::RightEdge: return QString::fromStdString(plane_.edgeLetter(ScreenEdge::Right));
    case Qt::TopEdge: return QString::fromStdString(plane_.edgeLetter(ScreenEdge::Top));
    case Qt::BottomEdge: return QString::fromStdString(plane_.edgeLetter(ScreenEdge::Bottom));
  }
  return {};
}

QPointF SliceView::toWidget(const glm::dvec3& patient) const {
  return planeToWidget_.map(toQt(plane_.toPlane(patient)));
}

glm::dvec3 SliceView::toPatient(QPointF widgetPoint) const {
  const QPointF plane = planeToWidget_.inverted().map(widgetPoint);
  return plane_.toPatient({plane.x(), plane.y()});
}

// --- the slice image ---------------------------------------------------------------------------

void SliceView::ensureSlice() {
  if (!reformatter_ || sliceAt_ == plane_.position()) return;
  const double longest = std::max(extent_.width(), extent_.height());
  const double pixelSize = std::max(reformatter_->defaultPixelSize(), longest / kMaxSlicePixels);
  slice_ = reformatter_->reformat(plane_, extent_, pixelSize);
  sliceAt_ = plane_.position();
  greyWindow_.reset();
}

void SliceView::ensureGreyImage() {
  const Windowing& window = case_->visualState.windowing;
  if (greyWindow_ == window) return;
  greyWindow_ = window;
  grey_ = QImage();
  if (slice_.empty()) return;
  const auto low = static_cast<float>(window.level - window.width / 2.0);
  const auto scale = static_cast<float>(255.0 / std::max(1.0, window.width));
  grey_ = QImage(slice_.width, slice_.height, QImage::Format_Grayscale8);
  for (int y = 0; y < slice_.height; ++y) {
    uchar* row = grey_.scanLine(y);
    for (int x = 0; x < slice_.width; ++x) {
      const float value = slice_.at(x, y);
      row[x] = std::isnan(value)
                   ? 0
                   : static_cast<uchar>(std::clamp((value - low) * scale, 0.0F, 255.0F));
    }
  }
}

// --- painting ------------------------------------------------------------------------------------

void SliceView::paintEvent(QPaintEvent* /*event*/) {
  QPainter painter(this);
  painter.fillRect(rect(), Qt::black);
  if (case_ == nullptr) return;
  ensureSlice();
  ensureGreyImage();
  paintSlice(painter);
  paintSegments(painter);
  paintRoi(painter);
  paintCrosshair(painter);
  paintLetters(painter);
  paintText(painter);
}

void SliceView::paintSlice(QPainter& painter) const {
  if (grey_.isNull()) return;
  const double half = slice_.pixelSize / 2.0;
  const QRectF target(slice_.origin.x - half, slice_.origin.y - half,
                      slice_.width * slice_.pixelSize, slice_.height * slice_.pixelSize);
  painter.save();
  painter.setTransform(planeToWidget_);
  painter.setRenderHint(QPainter::SmoothPixmapTransform);
  painter.drawImage(target, grey_);
  painter.restore();
}

void SliceView::paintSegments(QPainter& painter) {
  const auto& appearances = case_->visualState.segments;
  const std::size_t count = std::min(appearances.size(), outlines_.size());
  painter.save();
  painter.setTransform(planeToWidget_);
  painter.setRenderHint(QPainter::Antialiasing);
  for (std::size_t i = 0; i < count; ++i) {
    const SegmentAppearance& look = appearances[i];
    if (!look.visible || look.opacity <= 0.0F) continue;
    const std::vector<QLineF>& lines = outlines_.lines(i, plane_);
    if (lines.empty()) continue;
    const QColor colour = QColor::fromRgbF(look.color.r, look.color.g, look.color.b,
                                           std::clamp(look.opacity, 0.0F, 1.0F));
    QPen pen(colour, static_cast<int>(i) == selectedSegment_ ? 3.5 : 1.5);
    pen.setCosmetic(true);  // pixels, not millimetres
    painter.setPen(pen);
    painter.drawLines(lines.data(), static_cast<int>(lines.size()));
  }
  painter.restore();
}

void SliceView::paintRoi(QPainter& painter) const {
  const RegionOfInterest& roi = case_->visualState.roi;
  if (!roi.enabled) return;
  const std::vector<glm::dvec2> outline = RoiSliceGeometry::outline(roi, plane_);
  if (outline.empty()) return;
  QPolygonF polygon;
  for (const glm::dvec2& p : outline) polygon << planeToWidget_.map(toQt(p));
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing);
  const QColor colour(255, 170, 0);
  painter.setPen(QPen(colour, 1.5));
  painter.setBrush(Qt::NoBrush);
  painter.drawPolygon(polygon);
  painter.setBrush(colour);
  for (const RoiSliceGeometry::Handle& handle : RoiSliceGeometry::handles(roi, plane_)) {
    const QPointF at = toWidget(handle.patient);
    if (handle.kind == RoiSliceGeometry::Handle::Kind::Centre) {
      painter.drawEllipse(at, kHandleRadius, kHandleRadius);
    } else {
      painter.drawRect(QRectF(at.x() - kHandleRadius, at.y() - kHandleRadius, 2 * kHandleRadius,
                              2 * kHandleRadius));
    }
  }
  painter.restore();
}

void SliceView::paintCrosshair(QPainter& painter) const {
  const QPointF c = toWidget(crosshair_);
  const double w = width();
  const double h = height();
  QColor horizontal = planeColour(dominantAxis(plane_.down()));
  QColor vertical = planeColour(dominantAxis(plane_.right()));
  horizontal.setAlpha(200);
  vertical.setAlpha(200);
  painter.setPen(QPen(horizontal, 1.0));
  painter.drawLine(QPointF(0.0, c.y()), QPointF(c.x() - kCrosshairGap, c.y()));
  painter.drawLine(QPointF(c.x() + kCrosshairGap, c.y()), QPointF(w, c.y()));
  painter.setPen(QPen(vertical, 1.0));
  painter.drawLine(QPointF(c.x(), 0.0), QPointF(c.x(), c.y() - kCrosshairGap));
  painter.drawLine(QPointF(c.x(), c.y() + kCrosshairGap), QPointF(c.x(), h));
}

void SliceView::paintLetters(QPainter& painter) const {
  QFont font = painter.font();
  font.setBold(true);
  painter.setFont(font);
  painter.setPen(QColor(255, 255, 255));
  const QRect area = rect().adjusted(3, 2, -3, -2);
  painter.drawText(area, Qt::AlignLeft | Qt::AlignVCenter, edgeLetter(Qt::LeftEdge));
  painter.drawText(area, Qt::AlignRight | Qt::AlignVCenter, edgeLetter(Qt::RightEdge));
  painter.drawText(area, Qt::AlignHCenter | Qt::AlignTop, edgeLetter(Qt::TopEdge));
  painter.drawText(area, Qt::AlignHCenter | Qt::AlignBottom, edgeLetter(Qt::BottomEdge));
  font.setBold(false);
  painter.setFont(font);
}

// The texts keep to the corners, clear of the letters at the edge midpoints: each may take
// a little less than half the width and is elided beyond it (the readout is in the status bar
// too).
void SliceView::paintText(QPainter& painter) const {
  painter.setPen(QColor(255, 220, 120));
  const int inset = static_cast<int>(kMargin) + 4;  // clear of the edge letters
  const QRect area = rect().adjusted(inset, 4, -inset, -4);
  const QFontMetrics metrics = painter.fontMetrics();
  const int corner = std::max(0, area.width() / 2 - metrics.horizontalAdvance(QLatin1Char('M')));
  const auto fitted = [&metrics, corner](const QString& text) {
    return metrics.elidedText(text, Qt::ElideRight, corner);
  };
  const char* names[] = {QT_TR_NOOP("Axial"), QT_TR_NOOP("Coronal"), QT_TR_NOOP("Sagittal")};
  painter.drawText(area, Qt::AlignLeft | Qt::AlignTop,
                   fitted(tr(names[static_cast<int>(orientation())])));
  const Windowing& window = case_->visualState.windowing;
  // The second line is below the top letter, so it may use the whole width.
  painter.drawText(area.adjusted(0, metrics.height(), 0, 0), Qt::AlignLeft | Qt::AlignTop,
                   tr("W %1  L %2").arg(window.width, 0, 'f', 0).arg(window.level, 0, 'f', 0));
  if (range_.count > 0) {
    const double coordinate = crosshair_[plane_.normalAxis()];
    QString position =
        tr("Slice %1 / %2 (%3 mm)").arg(slice() + 1).arg(range_.count).arg(coordinate, 0, 'f', 1);
    // Narrow views show the bare slice numbers rather than a cut-off sentence.
    if (metrics.horizontalAdvance(position) > corner) {
      position = QStringLiteral("%1 / %2").arg(slice() + 1).arg(range_.count);
    }
    painter.drawText(area, Qt::AlignLeft | Qt::AlignBottom, fitted(position));
  }
  if (!readout_.isEmpty())
    painter.drawText(area, Qt::AlignRight | Qt::AlignBottom, fitted(readout_));
}

void SliceView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  updateFit();
}

// --- interaction ---------------------------------------------------------------------------------

void SliceView::wheelEvent(QWheelEvent* event) {
  wheelRemainder_ += event->angleDelta().y();
  const int steps = wheelRemainder_ / 120;  // touchpads send fractions of a notch
  wheelRemainder_ -= steps * 120;
  if (steps != 0) {
    moveAlongNormal(steps * range_.step);
    updateReadout(event->position());
  }
  event->accept();
}

void SliceView::mousePressEvent(QMouseEvent* event) {
  if (case_ == nullptr || drag_ != Drag::None) return;
  pressPoint_ = event->position();
  if (event->button() == Qt::LeftButton) {
    if (const auto handle = handleAt(pressPoint_)) {
      drag_ = Drag::Roi;
      handle_ = *handle;
      roiAtPress_ = case_->visualState.roi;
      editSerial_ = EditId::nextEditSerial();
      return;
    }
    drag_ = Drag::Crosshair;
    setCrosshair(toPatient(pressPoint_));
    emit crosshairChanged(crosshair_);
  } else if (event->button() == Qt::RightButton || event->button() == Qt::MiddleButton) {
    drag_ = Drag::Window;
    windowAtPress_ = case_->visualState.windowing;
    editSerial_ = EditId::nextEditSerial();
  }
}

void SliceView::mouseMoveEvent(QMouseEvent* event) {
  const QPointF at = event->position();
  switch (drag_) {
    case Drag::Crosshair:
      setCrosshair(toPatient(at));
      emit crosshairChanged(crosshair_);
      break;
    case Drag::Window: dragWindow(at); break;
    case Drag::Roi: dragRoi(at); break;
    case Drag::None: break;
  }
  updateReadout(at);
}

void SliceView::mouseReleaseEvent(QMouseEvent* event) {
  if (event->buttons() == Qt::NoButton) drag_ = Drag::None;
}

void SliceView::leaveEvent(QEvent* event) {
  QWidget::leaveEvent(event);
  if (readout_.isEmpty()) return;
  readout_.clear();
  emit hovered(readout_);
  update();
}

void SliceView::updateReadout(QPointF widgetPoint) {
  QString text;
  if (reformatter_) {
    const glm::dvec3 p = toPatient(widgetPoint);
    if (const auto value = reformatter_->voxelValue(p)) {
      text = tr("HU %1 at (%2, %3, %4) mm")
                 .arg(*value)
                 .arg(p.x, 0, 'f', 1)
                 .arg(p.y, 0, 'f', 1)
                 .arg(p.z, 0, 'f', 1);
    }
  }
  if (text == readout_) return;
  readout_ = text;
  emit hovered(readout_);
  update();
}

std::optional<RoiSliceGeometry::Handle> SliceView::handleAt(QPointF widgetPoint) const {
  if (case_ == nullptr || !case_->visualState.roi.enabled) return std::nullopt;
  std::optional<RoiSliceGeometry::Handle> closest;
  double best = kHandleReach;
  for (const RoiSliceGeometry::Handle& handle :
       RoiSliceGeometry::handles(case_->visualState.roi, plane_)) {
    const QPointF offset = toWidget(handle.patient) - widgetPoint;
    const double distance = std::hypot(offset.x(), offset.y());
    if (distance <= best) {
      best = distance;
      closest = handle;
    }
  }
  return closest;
}

// Radiology convention: dragging right widens the window, dragging down raises the level (the
// image darkens). The rate follows the window so that narrow windows stay controllable.
void SliceView::dragWindow(QPointF widgetPoint) {
  const QPointF moved = widgetPoint - pressPoint_;
  const double rate = std::max(0.5, windowAtPress_.width / 250.0);
  VisualState after = case_->visualState;
  after.windowing.width = std::max(1.0, windowAtPress_.width + moved.x() * rate);
  after.windowing.level = windowAtPress_.level + moved.y() * rate;
  if (after.windowing == case_->visualState.windowing) return;
  emit edited(after, tr("Window and level"), EditId::kSliceWindowDrag, editSerial_);
}

void SliceView::dragRoi(QPointF widgetPoint) {
  const glm::dvec3 delta = toPatient(widgetPoint) - toPatient(pressPoint_);
  VisualState after = case_->visualState;
  after.roi = RoiSliceGeometry::dragged(roiAtPress_, handle_, delta);
  if (after.roi == case_->visualState.roi) return;
  const bool moving = handle_.kind == RoiSliceGeometry::Handle::Kind::Centre;
  emit edited(after, moving ? tr("Move region of interest") : tr("Resize region of interest"),
              EditId::kRoiHandleDrag, editSerial_);
}

}  // namespace diaphane::ui
