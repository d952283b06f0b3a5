#include "ui/VolumePanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>
#include <array>
#include <cmath>

#include "model/Case.h"
#include "model/ValueHistogram.h"
#include "model/Volume.h"
#include "ui/EditId.h"
#include "ui/TransferFunctionEditor.h"

namespace diaphane::ui {
namespace {

struct WindowPreset {
  const char* name;
  int level;
  int width;
};

// The usual CT windows (HU).
constexpr std::array<WindowPreset, 5> kWindowPresets{{
    {QT_TRANSLATE_NOOP("diaphane::ui::VolumePanel", "Soft tissue"), 40, 400},
    {QT_TRANSLATE_NOOP("diaphane::ui::VolumePanel", "Lung"), -600, 1500},
    {QT_TRANSLATE_NOOP("diaphane::ui::VolumePanel", "Bone"), 400, 1800},
    {QT_TRANSLATE_NOOP("diaphane::ui::VolumePanel", "Brain"), 40, 80},
    {QT_TRANSLATE_NOOP("diaphane::ui::VolumePanel", "Liver"), 60, 160},
}};

struct TransferPreset {
  const char* name;
  TransferFunction (*make)();
};

const std::array<TransferPreset, 5> kTransferPresets{{
    {QT_TRANSLATE_NOOP("diaphane::ui::VolumePanel", "CT soft tissue"),
     &TransferFunction::ctSoftTissue},
    {QT_TRANSLATE_NOOP("diaphane::ui::VolumePanel", "CT bone"), &TransferFunction::ctBone},
    {QT_TRANSLATE_NOOP("diaphane::ui::VolumePanel", "CT vessels (contrast)"),
     &TransferFunction::ctVessels},
    {QT_TRANSLATE_NOOP("diaphane::ui::VolumePanel", "CT lung"), &TransferFunction::ctLung},
    {QT_TRANSLATE_NOOP("diaphane::ui::VolumePanel", "MR default"), &TransferFunction::mrDefault},
}};

// Bins of the HU histogram behind the transfer function: finer than the editor is wide is
// wasted.
constexpr int kHistogramBins = 256;
// Room left around a segment fitted by the ROI, so its surface is not clipped at the faces.
constexpr double kFitMarginMm = 2.0;

QSlider* makeSlider(const QString& name, int low, int high, QWidget* parent) {
  auto* slider = new QSlider(Qt::Horizontal, parent);
  slider->setObjectName(name);
  slider->setRange(low, high);
  return slider;
}

QSpinBox* makeHuSpinBox(const QString& name, int low, int high, QWidget* parent) {
  auto* box = new QSpinBox(parent);
  box->setObjectName(name);
  box->setRange(low, high);
  box->setSuffix(QStringLiteral(" HU"));
  return box;
}

QHBoxLayout* makeRow(QWidget* first, QWidget* second) {
  auto* row = new QHBoxLayout;
  row->addWidget(first, 1);
  row->addWidget(second);
  return row;
}

QFormLayout* makeForm() {
  auto* form = new QFormLayout;
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  return form;
}

}  // namespace

VolumePanel::VolumePanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("volumePanel"));
  auto* content = new QWidget;
  auto* sections = new QVBoxLayout(content);
  sections->addWidget(buildWindowSection());
  sections->addWidget(buildTransferFunctionSection());
  sections->addWidget(buildColorSection());
  sections->addWidget(buildRoiSection());
  sections->addStretch();
  // The sections are taller than a dock shares with others: they scroll, never squeeze.
  auto* scroll = new QScrollArea(this);
  scroll->setObjectName(QStringLiteral("volumeScroll"));
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(content);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(scroll);
  setSegments(nullptr);
  showState(state_);
}

// --- Window -----------------------------------------------------------------------------------

QGroupBox* VolumePanel::buildWindowSection() {
  auto* box = new QGroupBox(tr("Window"));
  windowPresets_ = new QComboBox(box);
  windowPresets_->setObjectName(QStringLiteral("windowPresets"));
  windowPresets_->addItem(tr("Choose..."));
  for (const WindowPreset& preset : kWindowPresets) windowPresets_->addItem(tr(preset.name));
  connect(windowPresets_, &QComboBox::activated, this, &VolumePanel::applyWindowPreset);
  level_ = makeSlider(QStringLiteral("windowLevel"), -1024, 3071, box);
  width_ = makeSlider(QStringLiteral("windowWidth"), 1, 4000, box);
  // The fields take any window a case can hold (a drag in a slice view, an MR case); the sliders
  // cover the usual CT range.
  levelBox_ = makeHuSpinBox(QStringLiteral("windowLevelValue"), -32768, 32767, box);
  widthBox_ = makeHuSpinBox(QStringLiteral("windowWidthValue"), 1, 65535, box);
  trackSliderDrags(level_);
  trackSliderDrags(width_);
  const auto onLevel = [this](int value, bool fromSlider) {
    if (showing_) return;
    state_.windowing.level = value;
    showState(state_);
    // Only a drag merges: a click on the groove or an arrow key is an entry of its own.
    emitEdit(tr("Window level"),
             fromSlider && level_->isSliderDown() ? EditId::kWindowLevel : EditId::kNone);
  };
  const auto onWidth = [this](int value, bool fromSlider) {
    if (showing_) return;
    state_.windowing.width = value;
    showState(state_);
    emitEdit(tr("Window width"),
             fromSlider && width_->isSliderDown() ? EditId::kWindowWidth : EditId::kNone);
  };
  connect(level_, &QSlider::valueChanged, this, [onLevel](int value) { onLevel(value, true); });
  connect(levelBox_, &QSpinBox::valueChanged, this,
          [onLevel](int value) { onLevel(value, false); });
  connect(width_, &QSlider::valueChanged, this, [onWidth](int value) { onWidth(value, true); });
  connect(widthBox_, &QSpinBox::valueChanged, this,
          [onWidth](int value) { onWidth(value, false); });
  auto* form = makeForm();
  form->addRow(tr("Preset"), windowPresets_);
  form->addRow(tr("Level"), makeRow(level_, levelBox_));
  form->addRow(tr("Width"), makeRow(width_, widthBox_));
  box->setLayout(form);
  return box;
}

void VolumePanel::applyWindowPreset(int index) {
  if (index <= 0) return;
  const WindowPreset& preset = kWindowPresets[static_cast<std::size_t>(index - 1)];
  state_.windowing = {static_cast<double>(preset.level), static_cast<double>(preset.width)};
  showState(state_);
  emitEdit(tr("Window preset %1").arg(tr(preset.name)), EditId::kNone);
  windowPresets_->setCurrentIndex(0);
}

void VolumePanel::showWindow() {
  const int level = static_cast<int>(std::lround(state_.windowing.level));
  const int width = static_cast<int>(std::lround(state_.windowing.width));
  level_->setValue(level);
  levelBox_->setValue(level);
  width_->setValue(width);
  widthBox_->setValue(width);
}

// --- Transfer function ------------------------------------------------------------------------

QGroupBox* VolumePanel::buildTransferFunctionSection() {
  auto* box = new QGroupBox(tr("Transfer function"));
  transferEnabled_ = new QCheckBox(tr("Colour and opacity by value"), box);
  transferEnabled_->setObjectName(QStringLiteral("transferFunctionEnabled"));
  connect(transferEnabled_, &QCheckBox::toggled, this, [this](bool on) {
    if (showing_) return;
    state_.transferFunction.enabled = on;
    showState(state_);
    emitEdit(on ? tr("Transfer function on") : tr("Transfer function off"), EditId::kNone);
  });
  transferPresets_ = new QComboBox(box);
  transferPresets_->setObjectName(QStringLiteral("transferFunctionPresets"));
  transferPresets_->addItem(tr("Custom"));
  for (const TransferPreset& preset : kTransferPresets) transferPresets_->addItem(tr(preset.name));
  connect(transferPresets_, &QComboBox::currentIndexChanged, this,
          &VolumePanel::applyTransferFunctionPreset);
  editor_ = new TransferFunctionEditor(box);
  connect(
      editor_, &TransferFunctionEditor::edited, this,
      [this](const TransferFunction& after, const QString& description, int editId, int serial) {
        state_.transferFunction = after;
        lastSource_ = editor_;
        showState(state_);
        emit edited(state_, description, editId, serial);
      });
  greyscaleOpacity_ = makeValueControl(QStringLiteral("greyscaleOpacity"), 0.0, 1.0, 100.0, 2);
  connectValueControl(greyscaleOpacity_, tr("Greyscale opacity"), EditId::kGreyscaleOpacity,
                      [](VisualState& state, double value) {
                        state.transferFunction.greyscaleOpacity = static_cast<float>(value);
                      });
  auto* layout = new QVBoxLayout(box);
  layout->addWidget(transferEnabled_);
  auto* presetForm = makeForm();
  presetForm->addRow(tr("Preset"), transferPresets_);
  layout->addLayout(presetForm);
  layout->addWidget(editor_);
  auto* greyForm = makeForm();
  greyForm->addRow(tr("Greyscale opacity"),
                   makeRow(greyscaleOpacity_.slider, greyscaleOpacity_.box));
  layout->addLayout(greyForm);
  return box;
}

// A preset replaces the points (and the distance their opacity refers to) and switches the
// function on: picking one while it is off would otherwise seem to do nothing.
void VolumePanel::applyTransferFunctionPreset(int index) {
  if (showing_ || index <= 0) return;
  const TransferPreset& preset = kTransferPresets[static_cast<std::size_t>(index - 1)];
  const TransferFunction function = preset.make();
  state_.transferFunction.points = function.points;
  state_.transferFunction.unitDistanceMm = function.unitDistanceMm;
  state_.transferFunction.enabled = true;
  showState(state_);
  emitEdit(tr("Transfer function preset %1").arg(tr(preset.name)), EditId::kNone);
}

void VolumePanel::showTransferFunction() {
  const TransferFunction& function = state_.transferFunction;
  transferEnabled_->setChecked(function.enabled);
  int preset = 0;  // "Custom" unless the points are exactly those of a preset
  for (std::size_t i = 0; i < kTransferPresets.size(); ++i) {
    if (kTransferPresets[i].make().points == function.points) preset = static_cast<int>(i) + 1;
  }
  transferPresets_->setCurrentIndex(preset);
  editor_->setTransferFunction(function);
  editor_->setEnabled(function.enabled);
  showValue(greyscaleOpacity_, function.greyscaleOpacity);
  // The greyscale opacity only matters while the transfer function is off.
  greyscaleOpacity_.slider->setEnabled(!function.enabled);
  greyscaleOpacity_.box->setEnabled(!function.enabled);
}

void VolumePanel::setVolume(const Volume* volume) {
  editor_->setHistogram(volume != nullptr ? ValueHistogram(*volume, kHistogramBins)
                                          : ValueHistogram());
}

// --- Colour -----------------------------------------------------------------------------------

QGroupBox* VolumePanel::buildColorSection() {
  auto* box = new QGroupBox(tr("Colour"));
  hue_ = makeValueControl(QStringLiteral("hue"), -180.0, 180.0, 1.0, 0);
  hue_.box->setSuffix(QStringLiteral("°"));
  saturation_ = makeValueControl(QStringLiteral("saturation"), 0.0, 3.0, 100.0, 2);
  brightness_ = makeValueControl(QStringLiteral("brightness"), -1.0, 1.0, 100.0, 2);
  contrast_ = makeValueControl(QStringLiteral("contrast"), 0.0, 3.0, 100.0, 2);
  connectValueControl(hue_, tr("Hue"), EditId::kHue, [](VisualState& state, double value) {
    state.colorAdjustment.hueDegrees = value;
  });
  connectValueControl(
      saturation_, tr("Saturation"), EditId::kSaturation,
      [](VisualState& state, double value) { state.colorAdjustment.saturation = value; });
  connectValueControl(
      brightness_, tr("Brightness"), EditId::kBrightness,
      [](VisualState& state, double value) { state.colorAdjustment.brightness = value; });
  connectValueControl(
      contrast_, tr("Contrast"), EditId::kContrast,
      [](VisualState& state, double value) { state.colorAdjustment.contrast = value; });
  resetColor_ = new QPushButton(tr("Reset colour"), box);
  resetColor_->setObjectName(QStringLiteral("resetColor"));
  connect(resetColor_, &QPushButton::clicked, this, [this] {
    if (state_.colorAdjustment.isIdentity()) return;
    state_.colorAdjustment = {};
    showState(state_);
    emitEdit(tr("Reset colour"), EditId::kNone);
  });
  auto* form = makeForm();
  form->addRow(tr("Hue"), makeRow(hue_.slider, hue_.box));
  form->addRow(tr("Saturation"), makeRow(saturation_.slider, saturation_.box));
  form->addRow(tr("Brightness"), makeRow(brightness_.slider, brightness_.box));
  form->addRow(tr("Contrast"), makeRow(contrast_.slider, contrast_.box));
  form->addRow(resetColor_);
  box->setLayout(form);
  return box;
}

void VolumePanel::showColor() {
  const ColorAdjustment& color = state_.colorAdjustment;
  showValue(hue_, color.hueDegrees);
  showValue(saturation_, color.saturation);
  showValue(brightness_, color.brightness);
  showValue(contrast_, color.contrast);
  resetColor_->setEnabled(!color.isIdentity());
}

// --- Region of interest -----------------------------------------------------------------------

QGroupBox* VolumePanel::buildRoiSection() {
  auto* box = new QGroupBox(tr("Region of interest"));
  roiEnabled_ = new QCheckBox(tr("Clip to the region"), box);
  roiEnabled_->setObjectName(QStringLiteral("roiEnabled"));
  connect(roiEnabled_, &QCheckBox::toggled, this, [this](bool on) {
    if (showing_) return;
    state_.roi.enabled = on;
    showState(state_);
    emitEdit(on ? tr("ROI on") : tr("ROI off"), EditId::kNone);
  });
  roiShape_ = new QComboBox(box);
  roiShape_->setObjectName(QStringLiteral("roiShape"));
  roiShape_->addItems({tr("Box"), tr("Sphere")});
  connect(roiShape_, &QComboBox::currentIndexChanged, this, [this](int index) {
    if (showing_ || index < 0) return;
    state_.roi.shape = index == 1 ? RoiShape::Sphere : RoiShape::Box;
    showState(state_);
    emitEdit(tr("ROI shape"), EditId::kNone);
  });
  roiClipMeshes_ = new QCheckBox(tr("Clip meshes too"), box);
  roiClipMeshes_->setObjectName(QStringLiteral("roiClipMeshes"));
  connect(roiClipMeshes_, &QCheckBox::toggled, this, [this](bool on) {
    if (showing_) return;
    state_.roi.clipMeshes = on;
    showState(state_);
    emitEdit(tr("ROI mesh clipping"), EditId::kNone);
  });
  auto* layout = new QVBoxLayout(box);
  layout->addWidget(roiEnabled_);
  auto* form = makeForm();
  form->addRow(tr("Shape"), roiShape_);
  layout->addLayout(form);
  layout->addWidget(roiClipMeshes_);
  layout->addWidget(buildRoiFields());
  layout->addWidget(buildSegmentFit());
  return box;
}

// Centre, size and rotation as rows, the patient axes (LPS) as columns.
QWidget* VolumePanel::buildRoiFields() {
  auto* fields = new QWidget;
  auto* grid = new QGridLayout(fields);
  grid->setContentsMargins(0, 0, 0, 0);
  const std::array<QString, 3> axes{tr("x (L)"), tr("y (P)"), tr("z (S)")};
  for (int axis = 0; axis < 3; ++axis) {
    grid->addWidget(new QLabel(axes[static_cast<std::size_t>(axis)], fields), 0, axis + 1,
                    Qt::AlignHCenter);
  }
  const std::array<QString, 3> rows{tr("Centre (mm)"), tr("Size (mm)"), tr("Rotation (°)")};
  const std::array<RoiVector, 3> vectors{RoiVector::Center, RoiVector::Size, RoiVector::Rotation};
  for (std::size_t row = 0; row < vectors.size(); ++row) {
    grid->addWidget(new QLabel(rows[row], fields), static_cast<int>(row) + 1, 0);
    for (int axis = 0; axis < 3; ++axis) {
      QDoubleSpinBox* field = makeRoiField(vectors[row], axis);
      field->setParent(fields);
      grid->addWidget(field, static_cast<int>(row) + 1, axis + 1);
      roiFields_.push_back(field);
    }
  }
  return fields;
}

QDoubleSpinBox* VolumePanel::makeRoiField(RoiVector vector, int axis) {
  static constexpr std::array<const char*, 3> kNames{"roiCenter", "roiSize", "roiRotation"};
  static constexpr std::array<char, 3> kAxes{'X', 'Y', 'Z'};
  auto* field = new QDoubleSpinBox;
  field->setObjectName(QString::fromLatin1(kNames[static_cast<std::size_t>(vector)]) +
                       QLatin1Char(kAxes[static_cast<std::size_t>(axis)]));
  field->setDecimals(1);
  // The size field shows the full extent, which is what one measures; the model keeps half.
  if (vector == RoiVector::Center) field->setRange(-10000.0, 10000.0);
  if (vector == RoiVector::Size) field->setRange(0.1, 10000.0);
  if (vector == RoiVector::Rotation) field->setRange(-180.0, 180.0);
  // Three fields share a narrow dock; the keyboard and the wheel still step them.
  field->setButtonSymbols(QAbstractSpinBox::NoButtons);
  field->setAlignment(Qt::AlignRight);
  field->installEventFilter(this);
  connect(field, &QDoubleSpinBox::valueChanged, this,
          [this, vector, axis, field](double value) { setRoiField(vector, axis, value, field); });
  return field;
}

void VolumePanel::setRoiField(RoiVector vector, int axis, double value, QObject* source) {
  if (showing_) return;
  QString description;
  switch (vector) {
    case RoiVector::Center:
      state_.roi.center[axis] = value;
      description = tr("ROI centre");
      break;
    case RoiVector::Size:
      state_.roi.halfSize[axis] = value / 2.0;
      description = tr("ROI size");
      break;
    case RoiVector::Rotation:
      state_.roi.rotationDegrees[axis] = value;
      description = tr("ROI rotation");
      break;
  }
  const int serial = serialFor(source);
  showState(state_);
  emit edited(state_, description, EditId::kRoiField, serial);
}

QWidget* VolumePanel::buildSegmentFit() {
  auto* fit = new QWidget;
  auto* row = new QHBoxLayout(fit);
  row->setContentsMargins(0, 0, 0, 0);
  roiSegments_ = new QComboBox(fit);
  roiSegments_->setObjectName(QStringLiteral("roiSegment"));
  roiSegments_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  roiSegments_->setMinimumContentsLength(8);
  roiFit_ = new QPushButton(tr("Fit to segment"), fit);
  roiFit_->setObjectName(QStringLiteral("roiFitToSegment"));
  connect(roiFit_, &QPushButton::clicked, this,
          [this] { fitRoiToSegment(roiSegments_->currentIndex()); });
  row->addWidget(roiSegments_, 1);
  row->addWidget(roiFit_);
  return fit;
}

void VolumePanel::setSegments(const Case* shownCase) {
  const QSignalBlocker blocker(roiSegments_);
  roiSegments_->clear();
  segmentBounds_.clear();
  if (shownCase != nullptr) {
    for (const Segment& segment : shownCase->segments) {
      const QString name = QString::fromStdString(segment.name);
      roiSegments_->addItem(name.isEmpty() ? tr("Segment %1").arg(roiSegments_->count() + 1)
                                           : name);
      segmentBounds_.push_back(segment.mesh ? segment.mesh->bounds() : Bounds{});
    }
  }
  roiSegments_->setEnabled(!segmentBounds_.empty());
  roiFit_->setEnabled(!segmentBounds_.empty());
}

void VolumePanel::setSelectedSegment(int index) {
  if (index >= 0 && index < roiSegments_->count()) roiSegments_->setCurrentIndex(index);
}

void VolumePanel::fitRoiToSegment(int index) {
  if (index < 0 || index >= static_cast<int>(segmentBounds_.size())) return;
  const Bounds& bounds = segmentBounds_[static_cast<std::size_t>(index)];
  if (bounds.empty) return;
  RegionOfInterest& roi = state_.roi;
  roi.center = (bounds.min + bounds.max) * 0.5;
  roi.halfSize = (bounds.max - bounds.min) * 0.5 + glm::dvec3(kFitMarginMm);
  roi.rotationDegrees = glm::dvec3(0.0);
  roi.enabled = true;
  lastSource_ = nullptr;  // a field edited next is its own entry
  showState(state_);
  emitEdit(tr("Fit ROI to segment"), EditId::kNone);
}

void VolumePanel::showRoi() {
  const RegionOfInterest& roi = state_.roi;
  roiEnabled_->setChecked(roi.enabled);
  roiShape_->setCurrentIndex(roi.shape == RoiShape::Sphere ? 1 : 0);
  roiClipMeshes_->setChecked(roi.clipMeshes);
  for (int axis = 0; axis < 3; ++axis) {
    const auto at = static_cast<std::size_t>(axis);
    showValue(roiFields_[at], roi.center[axis]);
    showValue(roiFields_[3 + at], 2.0 * roi.halfSize[axis]);
    showValue(roiFields_[6 + at], roi.rotationDegrees[axis]);
  }
}

// --- Shared -----------------------------------------------------------------------------------

VolumePanel::ValueControl VolumePanel::makeValueControl(const QString& name, double low,
                                                        double high, double scale, int decimals) {
  ValueControl control;
  control.scale = scale;
  control.slider = makeSlider(name, static_cast<int>(std::lround(low * scale)),
                              static_cast<int>(std::lround(high * scale)), this);
  control.box = new QDoubleSpinBox(this);
  control.box->setObjectName(name + QStringLiteral("Value"));
  control.box->setRange(low, high);
  control.box->setDecimals(decimals);
  control.box->setSingleStep(1.0 / scale);
  return control;
}

void VolumePanel::connectValueControl(const ValueControl& control, const QString& description,
                                      int editId, std::function<void(VisualState&, double)> set) {
  trackSliderDrags(control.slider);
  control.box->installEventFilter(this);
  const auto apply = [this, description, editId, set = std::move(set)](double value,
                                                                       QObject* source) {
    if (showing_) return;
    set(state_, value);
    const int serial = serialFor(source);
    showState(state_);
    // A slider step that is not a drag (groove click, arrow key, wheel) merges with nothing.
    const auto* slider = qobject_cast<const QSlider*>(source);
    emit edited(state_, description,
                slider != nullptr && !slider->isSliderDown() ? EditId::kNone : editId, serial);
  };
  connect(control.slider, &QSlider::valueChanged, this,
          [apply, slider = control.slider, scale = control.scale](int value) {
            apply(value / scale, slider);
          });
  connect(control.box, &QDoubleSpinBox::valueChanged, this,
          [apply, box = control.box](double value) { apply(value, box); });
}

// A slider drag is one history entry: each press starts a new one.
void VolumePanel::trackSliderDrags(QSlider* slider) {
  connect(slider, &QSlider::sliderPressed, this, [this, slider] {
    editSerial_ = EditId::nextEditSerial();
    lastSource_ = slider;
  });
}

void VolumePanel::showValue(const ValueControl& control, double value) {
  control.slider->setValue(static_cast<int>(std::lround(value * control.scale)));
  showValue(control.box, value);
}

// Leaves a box alone when it already shows the value: rewriting the text of the box being typed
// into would move the cursor (and turn "2" into "2.0" before the user types the next digit).
void VolumePanel::showValue(QDoubleSpinBox* box, double value) {
  const double step = std::pow(10.0, -box->decimals());
  if (std::abs(box->value() - value) < 0.5 * step) return;
  box->setValue(value);
}

int VolumePanel::serialFor(QObject* source) {
  if (source != lastSource_) {
    editSerial_ = EditId::nextEditSerial();
    lastSource_ = source;
  }
  return editSerial_;
}

bool VolumePanel::eventFilter(QObject* watched, QEvent* event) {
  // Coming back to a field to type again is a new entry, even when no other field came between.
  if (event->type() == QEvent::FocusIn) lastSource_ = nullptr;
  return QWidget::eventFilter(watched, event);
}

void VolumePanel::showState(const VisualState& state) {
  state_ = state;
  showing_ = true;
  showWindow();
  showTransferFunction();
  showColor();
  showRoi();
  showing_ = false;
}

void VolumePanel::emitEdit(const QString& description, int editId) {
  emit edited(state_, description, editId, editSerial_);
}

}  // namespace diaphane::ui
