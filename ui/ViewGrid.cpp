#include "ui/ViewGrid.h"

#include <QGridLayout>

namespace diaphane::ui {

ViewGrid::ViewGrid(QWidget* main, std::array<QWidget*, 3> others, QWidget* parent)
    : QWidget(parent), main_(main), others_(others) {
  setObjectName(QStringLiteral("viewGrid"));
  grid_ = new QGridLayout(this);
  grid_->setContentsMargins(0, 0, 0, 0);
  grid_->setSpacing(2);
  main_->setParent(this);
  for (QWidget* view : others_) view->setParent(this);
  setLayoutKind(Layout::OneLargeThreeSmall);
}

void ViewGrid::clearGrid() {
  for (QWidget* view : {main_, others_[0], others_[1], others_[2]}) grid_->removeWidget(view);
  for (int i = 0; i < 3; ++i) {
    grid_->setRowStretch(i, 0);
    grid_->setColumnStretch(i, 0);
  }
}

void ViewGrid::setLayoutKind(Layout layout) {
  layout_ = layout;
  clearGrid();
  const bool slices = layout != Layout::ThreeDOnly;
  for (QWidget* view : others_) view->setVisible(slices);
  switch (layout) {
    case Layout::ThreeDOnly: grid_->addWidget(main_, 0, 0); break;
    case Layout::TwoByTwo:
      // Radiology's usual arrangement: axial top left, 3D top right, coronal and sagittal below.
      grid_->addWidget(others_[0], 0, 0);
      grid_->addWidget(main_, 0, 1);
      grid_->addWidget(others_[1], 1, 0);
      grid_->addWidget(others_[2], 1, 1);
      grid_->setRowStretch(0, 1);
      grid_->setRowStretch(1, 1);
      grid_->setColumnStretch(0, 1);
      grid_->setColumnStretch(1, 1);
      break;
    case Layout::OneLargeThreeSmall:
      grid_->addWidget(main_, 0, 0, 3, 1);
      for (int i = 0; i < 3; ++i) {
        grid_->addWidget(others_[static_cast<std::size_t>(i)], i, 1);
        grid_->setRowStretch(i, 1);
      }
      grid_->setColumnStretch(0, 3);
      grid_->setColumnStretch(1, 1);
      break;
  }
}

}  // namespace diaphane::ui
