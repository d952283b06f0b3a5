#pragma once
// The central area: the 3D view and the three slice views in one of three layouts — the 3D view
// alone, a 2x2 grid, or the 3D view large with the three slice views in a column beside it.
// The views are reparented, never recreated, so switching keeps their state (and the GL
// context's uploads).
#include <QWidget>
#include <array>

class QGridLayout;

namespace diaphane::ui {

class ViewGrid : public QWidget {
  Q_OBJECT
 public:
  enum class Layout { ThreeDOnly, TwoByTwo, OneLargeThreeSmall };

  // `main` is the 3D view; `others` the axial, coronal and sagittal views.
  ViewGrid(QWidget* main, std::array<QWidget*, 3> others, QWidget* parent = nullptr);
  void setLayoutKind(Layout layout);
  [[nodiscard]] Layout layoutKind() const { return layout_; }

 private:
  void clearGrid();

  QWidget* main_;
  std::array<QWidget*, 3> others_;
  QGridLayout* grid_ = nullptr;
  Layout layout_ = Layout::OneLargeThreeSmall;
};

}  // namespace diaphane::ui
