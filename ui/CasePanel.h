#pragma once
// The Case dock: the patient, study and series metadata, and the segment list. Each segment has
// a visibility check, a colour swatch (click to choose), an opacity slider and its triangle
// count; a filter box and "show / hide the listed ones" keep it usable with a hundred segments
// or more. Changes are reported as edits of the visual state, which the window makes undoable;
// selecting a segment is reported too (the 3D view and the ROI tools follow it).
#include <QWidget>

#include "model/VisualState.h"

namespace diaphane {
class Case;
}

class QLabel;
class QLineEdit;
class QSlider;
class QToolButton;
class QTreeWidget;
class QTreeWidgetItem;

namespace diaphane::ui {

class CasePanel : public QWidget {
  Q_OBJECT
 public:
  explicit CasePanel(QWidget* parent = nullptr);
  void setCase(const Case* shownCase);
  // Shows the segments' appearance in `state` without reporting edits.
  void showState(const VisualState& state);
  void setSelectedSegment(int index);
  [[nodiscard]] int selectedSegment() const;

 signals:
  void edited(const diaphane::VisualState& after, const QString& description, int editId,
              int editSerial);
  void segmentSelected(int index);

 private:
  enum Column { kNameColumn, kColorColumn, kOpacityColumn, kTrianglesColumn };

  QWidget* buildSegmentTools();
  void fillMetadata(const Case& shownCase);
  void fillSegments(const Case& shownCase);
  QToolButton* makeSwatch(int index);
  QSlider* makeOpacitySlider(int index);
  void applyFilter(const QString& text);
  void onItemChanged(QTreeWidgetItem* item, int column);
  void chooseColor(int index);
  void setListedVisible(bool visible);
  void emitEdit(const VisualState& after, const QString& description, int editId = -1);
  [[nodiscard]] QString segmentName(int index) const;

  const Case* case_ = nullptr;
  VisualState state_;
  bool showing_ = false;
  int editSerial_ = 0;
  QTreeWidget* metadata_ = nullptr;
  QLineEdit* filter_ = nullptr;
  QTreeWidget* segments_ = nullptr;
  QLabel* summary_ = nullptr;
};

}  // namespace diaphane::ui
