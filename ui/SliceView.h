#pragma once
// A 2D view of one index slice of the volume, greyscale through the case's windowing, shown in
// radiological orientation for axis-aligned volumes and drawn with
// the physical aspect ratio. The wheel moves through the slices.
#include <QImage>
#include <QWidget>

namespace diaphane {
class Case;
}

namespace diaphane::ui {

class SliceView : public QWidget {
  Q_OBJECT
 public:
  explicit SliceView(QWidget* parent = nullptr);
  void setCase(const Case* shownCase);
  void setSlice(int slice);
  // Redraws after a change of the case's visual state (the window).
  void refresh();
  [[nodiscard]] int slice() const { return slice_; }
  [[nodiscard]] int sliceCount() const;

 signals:
  void sliceChanged(int slice);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  void rebuildImage();

  const Case* case_ = nullptr;
  int slice_ = 0;
  QImage image_;
};

}  // namespace diaphane::ui
