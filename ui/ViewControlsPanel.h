#pragma once
// The first of the view tools: the render mode and the window (level and width, with CT
// presets). Each change is reported as an edit of the visual state; the window turns it into an
// undoable command, so a slider drag becomes one history entry.
#include <QWidget>

#include "model/VisualState.h"

class QComboBox;
class QSlider;
class QSpinBox;

namespace diaphane::ui {

class ViewControlsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ViewControlsPanel(QWidget* parent = nullptr);
  // Shows `state` without reporting edits.
  void showState(const VisualState& state);

 signals:
  void edited(const diaphane::VisualState& after, const QString& description, int editId,
              int editSerial);

 private:
  void buildModeBox();
  void buildWindowControls();
  void emitEdit(const QString& description, int editId);
  void applyPreset(int index);

  VisualState state_;
  bool showing_ = false;
  int editSerial_ = 0;
  QComboBox* mode_ = nullptr;
  QComboBox* presets_ = nullptr;
  QSlider* level_ = nullptr;
  QSlider* width_ = nullptr;
  QSpinBox* levelBox_ = nullptr;
  QSpinBox* widthBox_ = nullptr;
};

}  // namespace diaphane::ui
