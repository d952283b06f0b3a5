#pragma once
// The Render dock: the render mode, the sampling quality (the ray step, a preference of this
// workstation and not part of the case), gradient shading, the background, the desktop stereo
// mode with its interpupillary distance, and the camera bookmarks. Changes of the visual state
// are reported as edits, which the window makes undoable; the step and the stereo settings are
// reported on their own: like the window layout they are how this screen shows the case, kept in
// the workstation's settings, not case state.
#include <QWidget>

#include "model/VisualState.h"
#include "render/StereoMode.h"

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
  // Pre-integrated classification (render::RendererSettings::preintegrated), a preference of
  // this machine like the step.
  [[nodiscard]] bool preintegrated() const;
  [[nodiscard]] render::StereoMode stereoMode() const;
  [[nodiscard]] double interpupillaryMm() const;
  // As if the user chose `mode` in the stereo box (the View menu's stereo entries use it).
  void setStereoMode(render::StereoMode mode);

 signals:
  void edited(const diaphane::VisualState& after, const QString& description, int editId,
              int editSerial);
  // The ray step (0: the renderer's own) or the integrator changed.
  void samplingChanged(double stepMm, bool preintegrated);
  void stereoChanged(diaphane::render::StereoMode mode, double interpupillaryMm);
  void addBookmarkRequested();
  void goToBookmarkRequested(int index);

 private:
  void buildModeBox();
  void buildQualityControls();
  void buildBackgroundBox();
  void buildStereoControls();
  void applyStereo();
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
  QCheckBox* preintegrated_ = nullptr;
  QCheckBox* shading_ = nullptr;
  QComboBox* background_ = nullptr;
  QComboBox* stereo_ = nullptr;
  QDoubleSpinBox* interpupillary_ = nullptr;
  QListWidget* bookmarks_ = nullptr;
};

}  // namespace diaphane::ui
