// The three slice views on a synthetic case: a ramp volume (value = i + 2j + 3k) and one box
// segment. The wheel steps one voxel along the normal, a click puts the crosshair under the
// cursor, a right drag edits the window as one undoable drag, the letters follow the
// orientation, the segment's outline is drawn in its colour and disappears when hidden, and ROI
// handles move and resize the region by the dragged distance.
#include <QApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QtTest>
#include <cmath>
#include <memory>
#include <numbers>

#include "model/Case.h"
#include "ui/EditId.h"
#include "ui/SliceView.h"

using diaphane::ui::SliceView;
using namespace diaphane;

namespace {

const glm::ivec3 kDims(40, 30, 20);
const glm::dvec3 kSpacing(1.0, 1.5, 2.0);
const glm::dvec3 kOrigin(-20.0, -20.0, -20.0);
const glm::dvec3 kBoxMin(-8.0, -6.0, -8.0);
const glm::dvec3 kBoxMax(6.0, 8.0, 6.0);

std::shared_ptr<const Volume> rampVolume(glm::ivec3 dims, const glm::dvec3& spacing) {
  std::vector<std::int16_t> voxels(static_cast<std::size_t>(dims.x) *
                                   static_cast<std::size_t>(dims.y) *
                                   static_cast<std::size_t>(dims.z));
  std::size_t n = 0;
  for (int k = 0; k < dims.z; ++k) {
    for (int j = 0; j < dims.y; ++j) {
      for (int i = 0; i < dims.x; ++i) voxels[n++] = static_cast<std::int16_t>(i + 2 * j + 3 * k);
    }
  }
  glm::dmat4 indexToPatient(1.0);
  for (int axis = 0; axis < 3; ++axis) indexToPatient[axis][axis] = spacing[axis];
  indexToPatient[3] = glm::dvec4(kOrigin, 1.0);
  return std::make_shared<const Volume>(dims, indexToPatient, std::move(voxels));
}

std::shared_ptr<const Mesh> boxMesh(const glm::dvec3& low, const glm::dvec3& high) {
  auto mesh = std::make_shared<Mesh>();
  for (int i = 0; i < 8; ++i) {
    mesh->positions.emplace_back((i & 1) != 0 ? high.x : low.x, (i & 2) != 0 ? high.y : low.y,
                                 (i & 4) != 0 ? high.z : low.z);
  }
  const std::uint32_t quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& q : quads)
    mesh->indices.insert(mesh->indices.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
  mesh->computeNormals();
  return mesh;
}

std::shared_ptr<const Mesh> sphereMesh(const glm::dvec3& centre, double radius, int rings,
                                       int sectors) {
  auto mesh = std::make_shared<Mesh>();
  for (int r = 0; r <= rings; ++r) {
    const double theta = std::numbers::pi * r / rings;
    for (int s = 0; s < sectors; ++s) {
      const double phi = 2.0 * std::numbers::pi * s / sectors;
      mesh->positions.emplace_back(centre + radius * glm::dvec3(std::sin(theta) * std::cos(phi),
                                                                std::sin(theta) * std::sin(phi),
                                                                std::cos(theta)));
    }
  }
  const auto at = [sectors](int r, int s) {
    return static_cast<std::uint32_t>(r * sectors + s % sectors);
  };
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < sectors; ++s) {
      mesh->indices.insert(mesh->indices.end(), {at(r, s), at(r + 1, s), at(r + 1, s + 1), at(r, s),
                                                 at(r + 1, s + 1), at(r, s + 1)});
    }
  }
  mesh->computeNormals();
  return mesh;
}

std::shared_ptr<Case> syntheticCase() {
  auto shownCase = std::make_shared<Case>();
  shownCase->name = "synthetic";
  shownCase->volume = rampVolume(kDims, kSpacing);
  Segment box;
  box.name = "box";
  box.defaultColor = {1.0F, 0.0F, 1.0F};  // magenta: no greyscale pixel, crosshair or text has it
  box.mesh = boxMesh(kBoxMin, kBoxMax);
  shownCase->segments.push_back(box);
  shownCase->syncAppearances();
  shownCase->visualState.windowing = {80.0, 200.0};
  return shownCase;
}

void sendMouse(QWidget* widget, QEvent::Type type, QPointF at, Qt::MouseButton button,
               Qt::MouseButtons buttons) {
  QMouseEvent event(type, at, widget->mapToGlobal(at), button, buttons, Qt::NoModifier);
  QApplication::sendEvent(widget, &event);
}

void drag(QWidget* widget, Qt::MouseButton button, QPointF from, QPointF to) {
  sendMouse(widget, QEvent::MouseButtonPress, from, button, button);
  sendMouse(widget, QEvent::MouseMove, (from + to) / 2.0, Qt::NoButton, button);
  sendMouse(widget, QEvent::MouseMove, to, Qt::NoButton, button);
  sendMouse(widget, QEvent::MouseButtonRelease, to, button, Qt::NoButton);
}

void wheel(QWidget* widget, QPointF at, int delta) {
  QWheelEvent event(at, widget->mapToGlobal(at), QPoint(), QPoint(0, delta), Qt::NoButton,
                    Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(widget, &event);
}

bool isMagenta(QRgb pixel) {
  return qRed(pixel) - qGreen(pixel) > 100 && qBlue(pixel) - qGreen(pixel) > 100;
}

bool magentaNear(const QImage& image, QPointF at) {
  for (int dy = -2; dy <= 2; ++dy) {
    for (int dx = -2; dx <= 2; ++dx) {
      const QPoint p(static_cast<int>(std::lround(at.x())) + dx,
                     static_cast<int>(std::lround(at.y())) + dy);
      if (image.rect().contains(p) && isMagenta(image.pixel(p))) return true;
    }
  }
  return false;
}

// Points along the four edges of the box's section, away from the corners and the crosshair.
std::vector<QPointF> outlinePoints(const SliceView& view) {
  const SlicePlane& plane = view.plane();
  const glm::dvec2 a = plane.toPlane(kBoxMin);
  const glm::dvec2 b = plane.toPlane(kBoxMax);
  const glm::dvec2 low = glm::min(a, b);
  const glm::dvec2 high = glm::max(a, b);
  std::vector<QPointF> points;
  for (const double f : {0.15, 0.35, 0.8}) {
    const glm::dvec2 along = glm::mix(low, high, f);
    for (const glm::dvec2 p : {glm::dvec2(along.x, low.y), glm::dvec2(along.x, high.y),
                               glm::dvec2(low.x, along.y), glm::dvec2(high.x, along.y)}) {
      points.push_back(view.toWidget(plane.toPatient(p)));
    }
  }
  return points;
}

struct Edit {
  VisualState after;
  int id;
  int serial;
};

}  // namespace

class SliceViewTest : public QObject {
  Q_OBJECT
 private slots:
  void init() {
    case_ = syntheticCase();
    views_.clear();
    for (const SliceOrientation orientation :
         {SliceOrientation::Axial, SliceOrientation::Coronal, SliceOrientation::Sagittal}) {
      auto view = std::make_unique<SliceView>(orientation);
      view->resize(360, 300);
      view->setCase(case_.get());
      view->show();
      QVERIFY(QTest::qWaitForWindowExposed(view.get()));
      views_.push_back(std::move(view));
    }
  }
  void cleanup() { views_.clear(); }

  void namesAndLettersFollowTheOrientation() {
    const QStringList names{"sliceViewAxial", "sliceViewCoronal", "sliceViewSagittal"};
    const QStringList letters{"RLAP", "RLSI", "APSI"};
    for (std::size_t v = 0; v < views_.size(); ++v) {
      const SliceView& view = *views_[v];
      QCOMPARE(view.objectName(), names[static_cast<int>(v)]);
      QCOMPARE(view.edgeLetter(Qt::LeftEdge) + view.edgeLetter(Qt::RightEdge) +
                   view.edgeLetter(Qt::TopEdge) + view.edgeLetter(Qt::BottomEdge),
               letters[static_cast<int>(v)]);
    }
  }

  void startsAtTheVolumeCentre() {
    const glm::dvec3 centre = kOrigin + (glm::dvec3(kDims) - 1.0) * 0.5 * kSpacing;
    for (const auto& view : views_) QVERIFY(glm::length(view->crosshair() - centre) < 1e-9);
    QCOMPARE(views_[0]->sliceCount(), kDims.z);
    QCOMPARE(views_[1]->sliceCount(), kDims.y);
    QCOMPARE(views_[2]->sliceCount(), kDims.x);
  }

  void wheelStepsOneVoxelAlongTheNormal() {
    const glm::dvec3 steps[] = {{0.0, 0.0, 2.0}, {0.0, 1.5, 0.0}, {-1.0, 0.0, 0.0}};
    for (std::size_t v = 0; v < views_.size(); ++v) {
      SliceView& view = *views_[v];
      std::vector<glm::dvec3> moves;
      connect(&view, &SliceView::crosshairChanged, this,
              [&moves](const glm::dvec3& p) { moves.push_back(p); });
      const glm::dvec3 before = view.crosshair();
      const int slice = view.slice();
      wheel(&view, QPointF(100, 100), 120);
      QCOMPARE(moves.size(), std::size_t{1});
      QVERIFY2(glm::length(moves[0] - (before + steps[v])) < 1e-9, qPrintable(view.objectName()));
      QVERIFY(glm::length(view.crosshair() - moves[0]) < 1e-12);
      QCOMPARE(view.slice(), slice + 1);
      wheel(&view, QPointF(100, 100), -240);
      QCOMPARE(moves.size(), std::size_t{2});
      QVERIFY(glm::length(moves[1] - (before - steps[v])) < 1e-9);
      view.disconnect(this);
    }
  }

  void clickPutsTheCrosshairUnderTheCursor() {
    for (const auto& view : views_) {
      std::vector<glm::dvec3> moves;
      connect(view.get(), &SliceView::crosshairChanged, this,
              [&moves](const glm::dvec3& p) { moves.push_back(p); });
      const glm::dvec3 before = view->crosshair();
      const double planeBefore = view->plane().position();
      const QPoint at(150, 110);
      const glm::dvec3 expected = view->toPatient(QPointF(at));
      QTest::mouseClick(view.get(), Qt::LeftButton, {}, at);
      QCOMPARE(moves.size(), std::size_t{1});
      QVERIFY(glm::length(moves[0] - expected) < 1e-9);
      QVERIFY(glm::length(view->crosshair() - expected) < 1e-9);
      QVERIFY(glm::length(expected - before) > 1.0);
      // The slice stays where it was: the point moved within the plane (the voxel plane nearest
      // the old crosshair, which the view shows).
      QCOMPARE(view->plane().position(), planeBefore);
      QVERIFY(std::abs(view->plane().signedDistance(before)) <= 0.5 * view->sliceStep() + 1e-9);
      QCOMPARE(view->plane().signedDistance(expected) + 1.0, 1.0);
      const QPointF back = view->toWidget(expected);
      QVERIFY(std::abs(back.x() - at.x()) < 1e-9 && std::abs(back.y() - at.y()) < 1e-9);
      view->disconnect(this);
    }
  }

  void rightDragEditsTheWindowAsOneDrag() {
    SliceView& view = *views_[0];
    std::vector<Edit> edits;
    connect(&view, &SliceView::edited, this,
            [&edits](const VisualState& after, const QString&, int id, int serial) {
              edits.push_back({after, id, serial});
            });
    drag(&view, Qt::RightButton, QPointF(100, 100), QPointF(160, 130));
    QVERIFY(edits.size() >= 2);
    for (const Edit& edit : edits) {
      QCOMPARE(edit.id, static_cast<int>(diaphane::ui::EditId::kSliceWindowDrag));
      QCOMPARE(edit.serial, edits.front().serial);
    }
    const Windowing& last = edits.back().after.windowing;
    QVERIFY2(last.width > 200.0 && last.level > 80.0,
             qPrintable(QString("W %1 L %2").arg(last.width).arg(last.level)));
    QVERIFY(edits.back().after.roi == case_->visualState.roi);  // nothing else changed
    const int firstSerial = edits.front().serial;
    edits.clear();
    drag(&view, Qt::MiddleButton, QPointF(100, 100), QPointF(80, 90));
    QVERIFY(!edits.empty());
    QVERIFY(edits.front().serial != firstSerial);
    QVERIFY(edits.back().after.windowing.width < 200.0);
  }

  void segmentOutlineIsDrawnInItsColourUntilHidden() {
    for (const auto& view : views_) {
      const std::vector<QPointF> points = outlinePoints(*view);
      const QImage shown = view->grab().toImage();
      for (const QPointF& p : points) {
        QVERIFY2(magentaNear(shown, p), qPrintable(QString("%1: no outline at (%2, %3)")
                                                       .arg(view->objectName())
                                                       .arg(p.x())
                                                       .arg(p.y())));
      }
      // Inside the box, away from its edges, there is only the greyscale slice.
      const glm::dvec3 inside = glm::mix(kBoxMin, kBoxMax, 0.3);
      QVERIFY(!magentaNear(shown, view->toWidget(inside)));
    }
    case_->visualState.segments[0].visible = false;
    for (const auto& view : views_) {
      view->refresh();
      const QImage hidden = view->grab().toImage();
      for (const QPointF& p : outlinePoints(*view)) QVERIFY(!magentaNear(hidden, p));
    }
  }

  void selectedSegmentIsDrawnThicker() {
    SliceView& view = *views_[0];
    const auto count = [&view] {
      const QImage image = view.grab().toImage();
      int magenta = 0;
      for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) magenta += isMagenta(image.pixel(x, y)) ? 1 : 0;
      }
      return magenta;
    };
    const int thin = count();
    view.setSelectedSegment(0);
    QVERIFY2(count() > thin * 3 / 2, qPrintable(QString::number(thin)));
  }

  void hoverReadsTheVoxelUnderTheCursor() {
    SliceView& view = *views_[1];
    QStringList readouts;
    connect(&view, &SliceView::hovered, this,
            [&readouts](const QString& text) { readouts << text; });
    // Off the centre, whose coronal plane lies halfway between two rows of voxels.
    view.setCrosshair({0.3, 2.2, -0.7});
    const QPointF at(171, 143);
    sendMouse(&view, QEvent::MouseMove, at, Qt::NoButton, Qt::NoButton);
    QCOMPARE(readouts.size(), 1);
    const glm::dvec3 p = view.toPatient(at);
    const glm::dvec3 index = (p - kOrigin) / kSpacing;
    const glm::dvec3 fraction = glm::abs(index - glm::floor(index) - 0.5);
    QVERIFY2(glm::all(glm::greaterThan(fraction, glm::dvec3(0.05))),
             "pick a point off the voxel borders");
    const glm::ivec3 voxel(glm::round(index));
    const int value = voxel.x + 2 * voxel.y + 3 * voxel.z;
    QVERIFY2(readouts[0].startsWith(QString("HU %1 at (").arg(value)), qPrintable(readouts[0]));
    QVERIFY(readouts[0].endsWith(" mm"));
    QCOMPARE(view.hoverReadout(), readouts[0]);
    // Outside the volume: no value.
    sendMouse(&view, QEvent::MouseMove, QPointF(2, 2), Qt::NoButton, Qt::NoButton);
    QCOMPARE(readouts.size(), 2);
    QVERIFY(readouts[1].isEmpty());
  }

  void roiHandlesMoveAndResizeByTheDraggedDistance() {
    RegionOfInterest& roi = case_->visualState.roi;
    roi.enabled = true;
    roi.center = {1.5, 1.75, -1.0};
    roi.halfSize = {5.0, 4.0, 3.0};
    SliceView& view = *views_[0];
    view.refresh();
    std::vector<Edit> edits;
    int crosshairMoves = 0;
    connect(&view, &SliceView::edited, this,
            [&edits](const VisualState& after, const QString&, int id, int serial) {
              edits.push_back({after, id, serial});
            });
    connect(&view, &SliceView::crosshairChanged, this, [&crosshairMoves] { ++crosshairMoves; });
    // The centre handle: the region moves by the dragged distance, within the plane.
    const QPointF from = view.toWidget(roi.center);
    const QPointF to = from + QPointF(25, 15);
    drag(&view, Qt::LeftButton, from, to);
    QVERIFY(!edits.empty());
    QCOMPARE(crosshairMoves, 0);
    QCOMPARE(edits.back().id, static_cast<int>(diaphane::ui::EditId::kRoiHandleDrag));
    const glm::dvec3 moved = view.toPatient(to) - view.toPatient(from);
    QVERIFY(glm::length(edits.back().after.roi.center - (roi.center + moved)) < 1e-9);
    QVERIFY(std::abs(moved.x) > 2.0 && std::abs(moved.y) > 1.0 && moved.z == 0.0);
    QVERIFY(edits.back().after.roi.halfSize == roi.halfSize);
    // The +x face handle: the face follows the cursor, the opposite face stays.
    const int firstSerial = edits.back().serial;
    edits.clear();
    const QPointF face = view.toWidget(roi.center + glm::dvec3(roi.halfSize.x, 0.0, 0.0));
    drag(&view, Qt::LeftButton, face, face + QPointF(18, 0));
    QVERIFY(!edits.empty());
    QVERIFY(edits.back().serial != firstSerial);
    const double grown = (view.toPatient(face + QPointF(18, 0)) - view.toPatient(face)).x;
    const RegionOfInterest& resized = edits.back().after.roi;
    QVERIFY(std::abs(resized.halfSize.x - (5.0 + grown / 2.0)) < 1e-9);
    QVERIFY(std::abs(resized.center.x - (1.5 + grown / 2.0)) < 1e-9);
    QVERIFY(std::abs((resized.center.x - resized.halfSize.x) - (roi.center.x - roi.halfSize.x)) <
            1e-9);
    QCOMPARE(crosshairMoves, 0);
  }

  // Rough timing of the costly paths on a CT-sized case; run with DIAPHANE_SLICE_TIMING=1.
  void timingOnALargeCase() {
    if (qEnvironmentVariableIsEmpty("DIAPHANE_SLICE_TIMING"))
      QSKIP("set DIAPHANE_SLICE_TIMING=1 to time");
    auto large = std::make_shared<Case>();
    large->volume = rampVolume({512, 512, 200}, {0.7, 0.7, 1.25});
    for (int s = 0; s < 20; ++s) {
      Segment segment;
      segment.name = "sphere";
      segment.defaultColor = {1.0F, 0.5F, 0.2F};
      const glm::dvec3 centre(kOrigin.x + 180.0 + 8.0 * s, kOrigin.y + 180.0, kOrigin.z + 125.0);
      segment.mesh = sphereMesh(centre, 20.0 + s, 100, 100);  // 20 000 triangles
      large->segments.push_back(segment);
    }
    large->syncAppearances();
    for (const auto& view : views_) {
      view->resize(700, 600);
      view->setCase(large.get());
      QElapsedTimer timer;
      timer.start();
      static_cast<void>(view->grab());
      const qint64 first = timer.restart();
      view->setSlice(view->slice() + 1);
      static_cast<void>(view->grab());
      const qint64 newSlice = timer.restart();
      large->visualState.windowing.width += 10.0;
      view->refresh();
      static_cast<void>(view->grab());
      const qint64 newWindow = timer.restart();
      view->refresh();
      static_cast<void>(view->grab());
      const qint64 repaint = timer.restart();
      qInfo("%s: first %lld ms, new slice %lld ms, new window %lld ms, repaint %lld ms",
            qPrintable(view->objectName()), first, newSlice, newWindow, repaint);
    }
  }

 private:
  std::shared_ptr<Case> case_;
  std::vector<std::unique_ptr<SliceView>> views_;
};

QTEST_MAIN(SliceViewTest)
#include "SliceViewTest.moc"
