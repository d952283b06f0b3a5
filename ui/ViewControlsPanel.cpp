#include "ViewControlsPanel.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <array>
#include <cmath>

#include "EditId.h"

namespace diaphane::ui {
namespace {

struct WindowPreset {
  const char* name;
  int level;
  int width;
};

// The usual CT windows (HU).
constexpr std::array<WindowPreset, 5> kPresets{{{QT_TRANSLATE_NOOP("diaphane::ui::ViewControlsPanel", "Soft tissue"), 40, 400},
                                                {QT_TRANSLATE_NOOP("diaphane::ui::ViewControlsPanel", "Lung"), -600, 1500},
                                                {QT_TRANSLATE_NOOP("diaphane::ui::ViewControlsPanel", "Bone"), 400, 1800},
                                                {QT_TRANSLATE_NOOP("diaphane::ui::ViewControlsPanel", "Brain"), 40, 80},
                                                {QT_TRANSLATE_NOOP("diaphane::ui::ViewControlsPanel", "Liver"), 60, 160}}};

constexpr std::array<RenderMode, 5> kModes{RenderMode::MeshesOnly, RenderMode::Hybrid, RenderMode::VolumeOnly,
                                           RenderMode::MaximumIntensity, RenderMode::DepthComplexity};

QSlider* makeSlider(const QString& name, int low, int high, QWidget* parent) {
  auto* slider = new QSlider(Qt::Horizontal, parent);
  slider->setObjectName(name);
  slider->setRange(low, high);
  return slider;
}

QSpinBox* makeSpinBox(const QString& name, int low, int high, QWidget* parent) {
  auto* box = new QSpinBox(parent);
  box->setObjectName(name);
  box->setRange(low, high);
  box->setSuffix(QStringLiteral(" HU"));
  return box;
}

}  // namespace

ViewControlsPanel::ViewControlsPanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("viewControls"));
  buildModeBox();
  buildWindowControls();
  auto* form = new QFormLayout(this);
  form->addRow(tr("Mode"), mode_);
  form->addRow(tr("Window preset"), presets_);
  auto* levelRow = new QHBoxLayout;
  levelRow->addWidget(level_);
  levelRow->addWidget(levelBox_);
  form->addRow(tr("Level"), levelRow);
  auto* widthRow = new QHBoxLayout;
  widthRow->addWidget(width_);
  widthRow->addWidget(widthBox_);
  form->addRow(tr("Width"), widthRow);
}

void ViewControlsPanel::buildModeBox() {
  mode_ = new QComboBox(this);
  mode_->setObjectName(QStringLiteral("renderMode"));
  mode_->addItems({tr("Meshes"), tr("Hybrid"), tr("Volume"), tr("Maximum intensity"), tr("Depth complexity")});
  connect(mode_, &QComboBox::currentIndexChanged, this, [this](int index) {
    if (index < 0 || showing_) return;
    state_.renderMode = kModes[static_cast<std::size_t>(index)];
    emitEdit(tr("Render mode"), -1);
  });
}

void ViewControlsPanel::buildWindowControls() {
  presets_ = new QComboBox(this);
  presets_->setObjectName(QStringLiteral("windowPresets"));
  presets_->addItem(tr("Choose..."));
  for (const WindowPreset& preset : kPresets) presets_->addItem(tr(preset.name));
  connect(presets_, &QComboBox::activated, this, &ViewControlsPanel::applyPreset);
  level_ = makeSlider(QStringLiteral("windowLevel"), -1024, 3071, this);
  width_ = makeSlider(QStringLiteral("windowWidth"), 1, 4000, this);
  levelBox_ = makeSpinBox(QStringLiteral("windowLevelValue"), -1024, 3071, this);
  widthBox_ = makeSpinBox(QStringLiteral("windowWidthValue"), 1, 4000, this);
  // A new drag is a new history entry; the values it passes through merge into it.
  for (QSlider* slider : {level_, width_}) {
    connect(slider, &QSlider::sliderPressed, this, [this] { ++editSerial_; });
  }
  const auto onLevel = [this](int value, bool fromSlider) {
    if (showing_) return;
    state_.windowing.level = value;
    showState(state_);
    emitEdit(tr("Window level"), fromSlider ? EditId::kWindowLevel : -1);
  };
  const auto onWidth = [this](int value, bool fromSlider) {
    if (showing_) return;
    state_.windowing.width = value;
    showState(state_);
    emitEdit(tr("Window width"), fromSlider ? EditId::kWindowWidth : -1);
  };
  connect(level_, &QSlider::valueChanged, this, [onLevel](int value) { onLevel(value, true); });
  connect(levelBox_, &QSpinBox::valueChanged, this, [onLevel](int value) { onLevel(value, false); });
  connect(width_, &QSlider::valueChanged, this, [onWidth](int value) { onWidth(value, true); });
  connect(widthBox_, &QSpinBox::valueChanged, this, [onWidth](int value) { onWidth(value, false); });
}

void ViewControlsPanel::applyPreset(int index) {
  if (index <= 0) return;
  const WindowPreset& preset = kPresets[static_cast<std::size_t>(index - 1)];
  state_.windowing = {static_cast<double>(preset.level), static_cast<double>(preset.width)};
  showState(state_);
  emitEdit(tr("Window preset %1").arg(tr(preset.name)), -1);
  presets_->setCurrentIndex(0);
}

void ViewControlsPanel::showState(const VisualState& state) {
  state_ = state;
  showing_ = true;
  for (std::size_t i = 0; i < kModes.size(); ++i) {
    if (kModes[i] == state.renderMode) mode_->setCurrentIndex(static_cast<int>(i));
  }
  level_->setValue(static_cast<int>(std::lround(state.windowing.level)));
  levelBox_->setValue(static_cast<int>(std::lround(state.windowing.level)));
  width_->setValue(static_cast<int>(std::lround(state.windowing.width)));
  widthBox_->setValue(static_cast<int>(std::lround(state.windowing.width)));
  showing_ = false;
}

void ViewControlsPanel::emitEdit(const QString& description, int editId) {
  emit edited(state_, description, editId, editSerial_);
}

}  // namespace diaphane::ui
