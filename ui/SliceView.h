#pragma once
// A reformatted 2D slice of the case in one standard orientation (axial, coronal or sagittal),
// in radiological convention and with the physical aspect ratio, sampled in patient space so
// that oblique and flipped volumes show as the patient lies. On top: the outlines of the visible
// segments, the region of interest with its drag handles, the crosshair, the orientation letters
// and text (slice, window, the value under the cursor).
//
// The slice passes through the crosshair point. The wheel moves it one voxel step along the
// normal, a left click or drag puts the crosshair under the cursor (both emit crosshairChanged);
// a right or middle drag sets the window (horizontal: width, vertical: level) and a drag of an
// ROI handle moves or resizes the region, each through `edited` as one undoable edit.
#include <QImage>
#include <QTransform>
#include <QWidget>
#include <glm/glm.hpp>
#include <memory>
#include <optional>

#include "geometry/PlaneRect.h"
#include "geometry/RoiSliceGeometry.h"
#include "geometry/SliceImage.h"
#include "geometry/SliceOrientation.h"
#include "geometry/SlicePlane.h"
#include "geometry/SliceRange.h"
#include "model/VisualState.h"
#include "ui/SegmentOutlineCache.h"

namespace diaphane {
class Case;
class SliceReformatter;
class Volume;
}  // namespace diaphane

namespace diaphane::ui {

class SliceView : public QWidget {
  Q_OBJECT
 public:
  explicit SliceView(SliceOrientation orientation, QWidget* parent = nullptr);
  ~SliceView() override;

  // Shows a case (null: nothing) with the crosshair at the centre of its volume.
  void setCase(const Case* shownCase);
  // Redraws after a change of the case's visual state (window, segments, ROI).
  void refresh();

  // Moves the slice through `patient` and the crosshair onto it. Emits nothing, so that linked
  // views can follow each other without loops.
  void setCrosshair(const glm::dvec3& patient);
  [[nodiscard]] glm::dvec3 crosshair() const { return crosshair_; }
  // The segment whose outline is drawn thicker; -1 for none.
  void setSelectedSegment(int index);
  [[nodiscard]] int selectedSegment() const { return selectedSegment_; }

  [[nodiscard]] SliceOrientation orientation() const { return plane_.orientation(); }
  [[nodiscard]] const SlicePlane& plane() const { return plane_; }
  // Slice index along the normal (0 at the lowest position) and the number of slices.
  [[nodiscard]] int slice() const;
  [[nodiscard]] int sliceCount() const { return range_.count; }
  [[nodiscard]] double sliceStep() const { return range_.step; }
  // Moves to slice `slice` (clamped); emits crosshairChanged when the slice moved.
  void setSlice(int slice);

  // The orientation letter drawn at the middle of a widget edge ("R", "L", "A", "P", "S", "I").
  [[nodiscard]] QString edgeLetter(Qt::Edge edge) const;
  // Patient point <-> widget point, on the current plane (the patient point is projected).
  [[nodiscard]] QPointF toWidget(const glm::dvec3& patient) const;
  [[nodiscard]] glm::dvec3 toPatient(QPointF widgetPoint) const;
  // The text under the cursor, as last emitted by `hovered`.
  [[nodiscard]] QString hoverReadout() const { return readout_; }

 signals:
  void crosshairChanged(const glm::dvec3& patient);
  void edited(const diaphane::VisualState& after, const QString& description, int editId,
              int editSerial);
  void hovered(const QString& readout);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  enum class Drag { None, Crosshair, Window, Roi };

  void computeRange();
  void placePlane();
  void updateFit();
  void moveAlongNormal(double distance);
  void ensureSlice();
  void ensureGreyImage();
  void updateReadout(QPointF widgetPoint);
  [[nodiscard]] std::optional<RoiSliceGeometry::Handle> handleAt(QPointF widgetPoint) const;
  void dragWindow(QPointF widgetPoint);
  void dragRoi(QPointF widgetPoint);

  void paintSlice(QPainter& painter) const;
  void paintSegments(QPainter& painter);
  void paintRoi(QPainter& painter) const;
  void paintCrosshair(QPainter& painter) const;
  void paintLetters(QPainter& painter) const;
  void paintText(QPainter& painter) const;

  const Case* case_ = nullptr;
  std::shared_ptr<const Volume> volume_;  // keeps the reformatter's volume alive
  std::unique_ptr<SliceReformatter> reformatter_;
  SlicePlane plane_;
  SliceRange range_;
  PlaneRect extent_;          // what the view fits: the volume box (or the scene) in the plane
  QTransform planeToWidget_;  // plane 2D mm -> widget pixels
  glm::dvec3 crosshair_{0.0};
  int selectedSegment_ = -1;

  SliceImage slice_;  // the reformatted values at sliceAt_
  std::optional<double> sliceAt_;
  QImage grey_;  // slice_ through greyWindow_
  std::optional<Windowing> greyWindow_;
  SegmentOutlineCache outlines_;

  Drag drag_ = Drag::None;
  QPointF pressPoint_;
  Windowing windowAtPress_;
  RegionOfInterest roiAtPress_;
  RoiSliceGeometry::Handle handle_;
  int editSerial_ = 0;
  int wheelRemainder_ = 0;
  QString readout_;
};

}  // namespace diaphane::ui
