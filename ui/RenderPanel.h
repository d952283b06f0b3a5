#pragma once
// The Render dock: the render mode, the sampling quality (the ray step, a preference of this
// workstation and not part of the case), gradient shading, the background, and the camera
// bookmarks. Changes of the visual state are reported as edits, which the window makes undoable;
// the step is reported on its own, as it is not undoable case state.
#include <QWidget>

#include "model/VisualState.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QListWidget;
class QListWidgetItem;
class QPushButton;

namespace diaphane::ui {

class RenderPanel : public QWidget {
  Q_OBJECT
 public:
  explicit RenderPanel(QWidget* parent = nullptr);
  // Shows `state` without reporting edits.
  void showState(const VisualState& state);
  // The automatic step of the open volume (half its smallest spacing), that "Standard" uses.
  void setAutomaticStep(double stepMm);
  // The ray step the renderer should use; 0 lets it choose (the automatic step).
  [[nodiscard]] double stepMm() const;

 signals:
  void edited(const diaphane::VisualState& after, const QString& description, int editId,
              int editSerial);
  void stepChanged(double stepMm);
  void addBookmarkRequested();
  void goToBookmarkRequested(int index);

 private:
  void buildModeBox();
  void buildQualityControls();
  void buildBackgroundBox();
  QWidget* buildBookmarks();
  void applyQuality(int index);
  void chooseBackground(int index);
  void renameBookmark(QListWidgetItem* item);
  void deleteSelectedBookmark();
  void emitEdit(const QString& description);

  VisualState state_;
  bool showing_ = false;
  double automaticStep_ = 0.5;
  QComboBox* mode_ = nullptr;
  QComboBox* quality_ = nullptr;
  QDoubleSpinBox* step_ = nullptr;
  QCheckBox* shading_ = nullptr;
  QComboBox* background_ = nullptr;
  QListWidget* bookmarks_ = nullptr;
};

}  // namespace diaphane::ui
