#pragma once
// The "Volume" dock: how the image volume is shown. The window (level and width, with CT
// presets), the transfer function (on/off, presets, the point editor over the HU histogram, and
// the greyscale opacity used when it is off), the colour adjustment (hue, saturation,
// brightness, contrast), and the region of interest (shape, centre, size, rotation, fitted to a
// segment on request). Like the other panels it never changes the case: each change is
// reported as an edit of the whole visual state, which the window turns into an undoable
// command and shows back through showState. A slider drag, a point drag or the typing into one
// field each becomes one history entry.
#include <QWidget>
#include <functional>
#include <vector>

#include "model/Mesh.h"
#include "model/VisualState.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QPushButton;
class QSlider;
class QSpinBox;

namespace diaphane {
class Case;
class Volume;
}  // namespace diaphane

namespace diaphane::ui {

class TransferFunctionEditor;

class VolumePanel : public QWidget {
  Q_OBJECT
 public:
  explicit VolumePanel(QWidget* parent = nullptr);

  // The volume whose histogram backs the transfer function editor; nullptr clears it.
  void setVolume(const Volume* volume);
  // Shows `state` without reporting edits.
  void showState(const VisualState& state);
  // The segments offered for "Fit to segment" (their mesh bounds are copied); nullptr clears.
  void setSegments(const Case* shownCase);
  // Selects a segment in the fit list, e.g. when the user picks one elsewhere.
  void setSelectedSegment(int index);
  // Fits the ROI around segment `index`'s mesh (its bounds plus a margin, unrotated, enabled)
  // and reports it as one edit; what the "Fit to segment" button does.
  void fitRoiToSegment(int index);

 signals:
  void edited(const diaphane::VisualState& after, const QString& description, int editId,
              int editSerial);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  // A slider and a spin box showing one value; the slider counts `scale` steps per unit.
  struct ValueControl {
    QSlider* slider = nullptr;
    QDoubleSpinBox* box = nullptr;
    double scale = 1.0;
  };
  // One numeric ROI field: which vector (centre, size or rotation) and which axis.
  enum class RoiVector { Center, Size, Rotation };

  QGroupBox* buildWindowSection();
  QGroupBox* buildTransferFunctionSection();
  QGroupBox* buildColorSection();
  QGroupBox* buildRoiSection();
  QWidget* buildRoiFields();
  QWidget* buildSegmentFit();
  ValueControl makeValueControl(const QString& name, double low, double high, double scale,
                                int decimals);
  void connectValueControl(const ValueControl& control, const QString& description, int editId,
                           std::function<void(VisualState&, double)> set);
  QDoubleSpinBox* makeRoiField(RoiVector vector, int axis);
  void trackSliderDrags(QSlider* slider);
  void applyWindowPreset(int index);
  void applyTransferFunctionPreset(int index);
  void setRoiField(RoiVector vector, int axis, double value, QObject* source);
  void showWindow();
  void showTransferFunction();
  void showColor();
  void showRoi();
  static void showValue(const ValueControl& control, double value);
  static void showValue(QDoubleSpinBox* box, double value);
  // A new history entry starts when the edit comes from another control than the last one.
  int serialFor(QObject* source);
  void emitEdit(const QString& description, int editId);

  VisualState state_;
  bool showing_ = false;
  int editSerial_ = 0;
  QObject* lastSource_ = nullptr;
  std::vector<Bounds> segmentBounds_;
  // Window
  QComboBox* windowPresets_ = nullptr;
  QSlider* level_ = nullptr;
  QSlider* width_ = nullptr;
  QSpinBox* levelBox_ = nullptr;
  QSpinBox* widthBox_ = nullptr;
  // Transfer function
  QCheckBox* transferEnabled_ = nullptr;
  QComboBox* transferPresets_ = nullptr;
  TransferFunctionEditor* editor_ = nullptr;
  ValueControl greyscaleOpacity_;
  // Colour
  ValueControl hue_;
  ValueControl saturation_;
  ValueControl brightness_;
  ValueControl contrast_;
  QPushButton* resetColor_ = nullptr;
  // Region of interest
  QCheckBox* roiEnabled_ = nullptr;
  QComboBox* roiShape_ = nullptr;
  QCheckBox* roiClipMeshes_ = nullptr;
  std::vector<QDoubleSpinBox*> roiFields_;  // centre x y z, size x y z, rotation x y z
  QComboBox* roiSegments_ = nullptr;
  QPushButton* roiFit_ = nullptr;
};

}  // namespace diaphane::ui
