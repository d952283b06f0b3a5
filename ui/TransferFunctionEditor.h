#pragma once
// The transfer function drawn over the volume's value histogram: x is HU, y is opacity 0..1,
// the curve runs through the control points, each drawn in its colour. Points are edited with
// the mouse (drag to move, click empty space to add, right-click or Delete to remove,
// double-click for the colour); every change is reported as an edit, never applied here, so the
// window can make it undoable and feed it back through setTransferFunction.
#include <QWidget>

#include "model/TransferFunction.h"
#include "model/ValueHistogram.h"

namespace diaphane::ui {

class TransferFunctionEditor : public QWidget {
  Q_OBJECT
 public:
  explicit TransferFunctionEditor(QWidget* parent = nullptr);

  // The background; an empty histogram clears it. The HU axis spans its value range.
  void setHistogram(const ValueHistogram& histogram);
  // Shows `function` without reporting an edit.
  void setTransferFunction(const TransferFunction& function);
  [[nodiscard]] const TransferFunction& transferFunction() const { return function_; }

  // Where point `index` is drawn, in widget coordinates.
  [[nodiscard]] QPoint pointPosition(int index) const;
  // Where the value (hu, alpha) is drawn, in widget coordinates.
  [[nodiscard]] QPoint positionOf(double hu, double alpha) const;
  // The HU axis: the histogram's range widened to take in every point.
  [[nodiscard]] double lowestHu() const { return lowHu_; }
  [[nodiscard]] double highestHu() const { return highHu_; }
  [[nodiscard]] int selectedPoint() const { return selected_; }
  // Recolours point `index` (its alpha stays), as the colour dialog does.
  void setPointColor(int index, const QColor& color);

  [[nodiscard]] QSize sizeHint() const override;
  [[nodiscard]] QSize minimumSizeHint() const override;

 signals:
  void edited(const diaphane::TransferFunction& after, const QString& description, int editId,
              int editSerial);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  [[nodiscard]] QRectF plotRect() const;
  [[nodiscard]] QPointF toWidget(double hu, double alpha) const;
  [[nodiscard]] double huAt(double x) const;
  [[nodiscard]] double alphaAt(double y) const;
  [[nodiscard]] int pointAt(const QPoint& position) const;
  [[nodiscard]] glm::vec3 colorAt(double hu) const;
  void updateRange();
  void addPoint(const QPoint& position);
  void removePoint(int index);
  void dragTo(const QPoint& position);
  void chooseColor(int index);
  void emitEdit(const QString& description, int editId);
  void paintHistogram(QPainter& painter) const;
  void paintCurve(QPainter& painter) const;
  void paintPoints(QPainter& painter) const;
  void paintAxisLabels(QPainter& painter) const;

  TransferFunction function_;
  ValueHistogram histogram_;
  double lowHu_ = -1024.0;
  double highHu_ = 3071.0;
  int selected_ = -1;
  int dragged_ = -1;  // the point under a left drag, -1 when none
  int serial_ = 0;
};

}  // namespace diaphane::ui
