#include "ui/RenderPanel.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QListWidget>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>
#include <algorithm>
#include <array>

#include "model/StereoRig.h"
#include "ui/EditId.h"

namespace diaphane::ui {
namespace {

constexpr std::array<RenderMode, 5> kModes{RenderMode::MeshesOnly, RenderMode::Hybrid,
                                           RenderMode::VolumeOnly, RenderMode::MaximumIntensity,
                                           RenderMode::DepthComplexity};

// Step multiples of the automatic step (half the smallest voxel spacing) for each quality.
constexpr std::array<double, 3> kQualityFactors{2.0, 1.0, 0.5};
constexpr int kCustomQuality = 3;

struct BackgroundChoice {
  const char* name;
  glm::vec3 color;
};
constexpr std::array<BackgroundChoice, 4> kBackgrounds{
    {{QT_TRANSLATE_NOOP("diaphane::ui::RenderPanel", "Black"), {0.0F, 0.0F, 0.0F}},
     {QT_TRANSLATE_NOOP("diaphane::ui::RenderPanel", "Dark grey"), {0.2F, 0.2F, 0.2F}},
     {QT_TRANSLATE_NOOP("diaphane::ui::RenderPanel", "Light grey"), {0.75F, 0.75F, 0.75F}},
     {QT_TRANSLATE_NOOP("diaphane::ui::RenderPanel", "White"), {1.0F, 1.0F, 1.0F}}}};

// In the order of the stereo box; the settings keep the name, so that a reordering keeps them.
struct StereoChoice {
  render::StereoMode mode;
  const char* settingsName;
  const char* label;
};
constexpr std::array<StereoChoice, 3> kStereoChoices{
    {{render::StereoMode::Off, "off", QT_TRANSLATE_NOOP("diaphane::ui::RenderPanel", "Off")},
     {render::StereoMode::SideBySide, "side-by-side",
      QT_TRANSLATE_NOOP("diaphane::ui::RenderPanel", "Side by side")},
     {render::StereoMode::Anaglyph, "anaglyph",
      QT_TRANSLATE_NOOP("diaphane::ui::RenderPanel", "Anaglyph (red-cyan)")}}};

const QString kStereoKey = QStringLiteral("view/stereoMode");
const QString kInterpupillaryKey = QStringLiteral("view/interpupillaryMm");
constexpr double kMaxInterpupillaryMm = 100.0;

}  // namespace

RenderPanel::RenderPanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("renderPanel"));
  buildModeBox();
  buildQualityControls();
  shading_ = new QCheckBox(tr("Gradient shading of the volume"), this);
  shading_->setObjectName(QStringLiteral("gradientShading"));
  connect(shading_, &QCheckBox::toggled, this, [this](bool on) {
    if (showing_) return;
    state_.gradientShading = on;
    emitEdit(on ? tr("Shading on") : tr("Shading off"));
  });
  buildBackgroundBox();
  buildStereoControls();
  auto* form = new QFormLayout;
  form->addRow(tr("Mode"), mode_);
  form->addRow(tr("Quality"), quality_);
  form->addRow(tr("Ray step"), step_);
  form->addRow(QString(), preintegrated_);
  form->addRow(QString(), shading_);
  form->addRow(tr("Background"), background_);
  form->addRow(tr("Stereo"), stereo_);
  form->addRow(tr("Eye distance"), interpupillary_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(buildBookmarks(), 1);
}

void RenderPanel::buildModeBox() {
  mode_ = new QComboBox(this);
  mode_->setObjectName(QStringLiteral("renderMode"));
  mode_->addItems(
      {tr("Meshes"), tr("Hybrid"), tr("Volume"), tr("Maximum intensity"), tr("Depth complexity")});
  connect(mode_, &QComboBox::currentIndexChanged, this, [this](int index) {
    if (index < 0 || showing_) return;
    state_.renderMode = kModes[static_cast<std::size_t>(index)];
    emitEdit(tr("Render mode"));
  });
}

// Quality and step are remembered across sessions: they depend on the machine, not the case.
void RenderPanel::buildQualityControls() {
  quality_ = new QComboBox(this);
  quality_->setObjectName(QStringLiteral("renderQuality"));
  quality_->addItems({tr("Fast"), tr("Standard"), tr("Fine"), tr("Custom")});
  step_ = new QDoubleSpinBox(this);
  step_->setObjectName(QStringLiteral("renderStep"));
  step_->setRange(0.05, 10.0);
  step_->setDecimals(2);
  step_->setSingleStep(0.05);
  step_->setSuffix(tr(" mm"));
  const QSettings settings;
  // A settings file edited by hand may hold anything.
  quality_->setCurrentIndex(
      std::clamp(settings.value(QStringLiteral("render/quality"), 1).toInt(), 0, kCustomQuality));
  step_->setValue(settings.value(QStringLiteral("render/stepMm"), automaticStep_).toDouble());
  step_->setEnabled(quality_->currentIndex() == kCustomQuality);
  connect(quality_, &QComboBox::currentIndexChanged, this, &RenderPanel::applyQuality);
  // Exact for a transfer function with sharp features between two samples, at about 1.1 to 1.6
  // times the cost of a step (docs/rendering.md, "Pre-integrated classification").
  preintegrated_ = new QCheckBox(tr("Pre-integrated classification"), this);
  preintegrated_->setObjectName(QStringLiteral("preintegrated"));
  preintegrated_->setChecked(
      settings.value(QStringLiteral("render/preintegrated"), false).toBool());
  connect(preintegrated_, &QCheckBox::toggled, this, [this](bool on) {
    QSettings().setValue(QStringLiteral("render/preintegrated"), on);
    emit samplingChanged(stepMm(), on);
  });
  connect(step_, &QDoubleSpinBox::valueChanged, this, [this] {
    if (showing_ || quality_->currentIndex() != kCustomQuality) return;
    QSettings().setValue(QStringLiteral("render/stepMm"), step_->value());
    emit samplingChanged(stepMm(), preintegrated());
  });
}

void RenderPanel::applyQuality(int index) {
  QSettings().setValue(QStringLiteral("render/quality"), index);
  step_->setEnabled(index == kCustomQuality);
  if (index != kCustomQuality) {
    showing_ = true;
    step_->setValue(automaticStep_ * kQualityFactors[static_cast<std::size_t>(index)]);
    showing_ = false;
  }
  emit samplingChanged(stepMm(), preintegrated());
}

void RenderPanel::setAutomaticStep(double stepMm) {
  automaticStep_ = stepMm;
  const int index = quality_->currentIndex();
  if (index == kCustomQuality) return;
  showing_ = true;
  step_->setValue(automaticStep_ * kQualityFactors[static_cast<std::size_t>(index)]);
  showing_ = false;
}

bool RenderPanel::preintegrated() const { return preintegrated_->isChecked(); }

double RenderPanel::stepMm() const {
  if (quality_->currentIndex() == 1) return 0.0;  // the renderer's own default
  return step_->value();
}

void RenderPanel::buildBackgroundBox() {
  background_ = new QComboBox(this);
  background_->setObjectName(QStringLiteral("background"));
  for (const BackgroundChoice& choice : kBackgrounds) background_->addItem(tr(choice.name));
  background_->addItem(tr("Other colour..."));
  connect(background_, &QComboBox::activated, this, &RenderPanel::chooseBackground);
}

void RenderPanel::chooseBackground(int index) {
  if (index < 0) return;
  if (index < static_cast<int>(kBackgrounds.size())) {
    state_.background = kBackgrounds[static_cast<std::size_t>(index)].color;
  } else {
    const glm::vec3& now = state_.background;
    const QColor chosen = QColorDialog::getColor(QColor::fromRgbF(now.r, now.g, now.b), this,
                                                 tr("Background colour"));
    if (!chosen.isValid()) {
      showState(state_);
      return;
    }
    state_.background = {static_cast<float>(chosen.redF()), static_cast<float>(chosen.greenF()),
                         static_cast<float>(chosen.blueF())};
  }
  emitEdit(tr("Background"));
}

// Stereo is remembered across sessions, like the quality: it belongs to the screen (and the
// glasses), not to the case.
void RenderPanel::buildStereoControls() {
  stereo_ = new QComboBox(this);
  stereo_->setObjectName(QStringLiteral("stereoMode"));
  stereo_->setToolTip(
      tr("Shows the 3D view as a stereo pair: side by side for a 3D screen or a viewer, "
         "as an anaglyph for red-cyan glasses"));
  for (const StereoChoice& choice : kStereoChoices) stereo_->addItem(tr(choice.label));
  interpupillary_ = new QDoubleSpinBox(this);
  interpupillary_->setObjectName(QStringLiteral("interpupillaryDistance"));
  interpupillary_->setToolTip(
      tr("The distance between the two eyes' cameras (interpupillary distance); "
         "objects at the focal point appear on the screen"));
  interpupillary_->setRange(0.0, kMaxInterpupillaryMm);
  interpupillary_->setDecimals(1);
  interpupillary_->setSingleStep(1.0);
  interpupillary_->setSuffix(tr(" mm"));
  const QSettings settings;
  const QString saved = settings.value(kStereoKey).toString();
  for (std::size_t i = 0; i < kStereoChoices.size(); ++i) {
    if (saved == QLatin1String(kStereoChoices[i].settingsName))
      stereo_->setCurrentIndex(static_cast<int>(i));
  }
  // A settings file edited by hand may hold anything: the spin box clamps it to its range.
  interpupillary_->setValue(
      settings.value(kInterpupillaryKey, StereoRig::kDefaultInterpupillaryMm).toDouble());
  interpupillary_->setEnabled(stereoMode() != render::StereoMode::Off);
  connect(stereo_, &QComboBox::currentIndexChanged, this, &RenderPanel::applyStereo);
  connect(interpupillary_, &QDoubleSpinBox::valueChanged, this, &RenderPanel::applyStereo);
}

void RenderPanel::applyStereo() {
  const int index = std::max(0, stereo_->currentIndex());
  QSettings settings;
  settings.setValue(kStereoKey,
                    QLatin1String(kStereoChoices[static_cast<std::size_t>(index)].settingsName));
  settings.setValue(kInterpupillaryKey, interpupillary_->value());
  interpupillary_->setEnabled(stereoMode() != render::StereoMode::Off);
  emit stereoChanged(stereoMode(), interpupillaryMm());
}

render::StereoMode RenderPanel::stereoMode() const {
  return kStereoChoices[static_cast<std::size_t>(std::max(0, stereo_->currentIndex()))].mode;
}

double RenderPanel::interpupillaryMm() const { return interpupillary_->value(); }

void RenderPanel::setStereoMode(render::StereoMode mode) {
  for (std::size_t i = 0; i < kStereoChoices.size(); ++i) {
    if (kStereoChoices[i].mode == mode) stereo_->setCurrentIndex(static_cast<int>(i));
  }
}

QWidget* RenderPanel::buildBookmarks() {
  auto* box = new QWidget(this);
  auto* layout = new QVBoxLayout(box);
  layout->setContentsMargins(0, 0, 0, 0);
  bookmarks_ = new QListWidget(box);
  bookmarks_->setObjectName(QStringLiteral("cameraBookmarks"));
  bookmarks_->setToolTip(tr("Saved views: double-click to go there, edit a name to rename it"));
  connect(bookmarks_, &QListWidget::itemDoubleClicked, this,
          [this](QListWidgetItem* item) { emit goToBookmarkRequested(bookmarks_->row(item)); });
  connect(bookmarks_, &QListWidget::itemChanged, this, &RenderPanel::renameBookmark);
  auto* add = new QPushButton(tr("Bookmark view"), box);
  add->setObjectName(QStringLiteral("addBookmark"));
  connect(add, &QPushButton::clicked, this, &RenderPanel::addBookmarkRequested);
  auto* go = new QPushButton(tr("Go"), box);
  go->setObjectName(QStringLiteral("goToBookmark"));
  connect(go, &QPushButton::clicked, this, [this] {
    if (bookmarks_->currentRow() >= 0) emit goToBookmarkRequested(bookmarks_->currentRow());
  });
  auto* remove = new QPushButton(tr("Delete"), box);
  remove->setObjectName(QStringLiteral("deleteBookmark"));
  connect(remove, &QPushButton::clicked, this, &RenderPanel::deleteSelectedBookmark);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(add);
  buttons->addWidget(go);
  buttons->addWidget(remove);
  layout->addWidget(bookmarks_, 1);
  layout->addLayout(buttons);
  return box;
}

void RenderPanel::renameBookmark(QListWidgetItem* item) {
  const int row = bookmarks_->row(item);
  if (showing_ || row < 0 || row >= static_cast<int>(state_.cameraBookmarks.size())) return;
  const std::string name = item->text().trimmed().toStdString();
  CameraBookmark& bookmark = state_.cameraBookmarks[static_cast<std::size_t>(row)];
  if (name.empty() || name == bookmark.name) {
    showState(state_);
    return;
  }
  bookmark.name = name;
  emitEdit(tr("Rename bookmark"));
}

void RenderPanel::deleteSelectedBookmark() {
  const int row = bookmarks_->currentRow();
  if (row < 0 || row >= static_cast<int>(state_.cameraBookmarks.size())) return;
  state_.cameraBookmarks.erase(state_.cameraBookmarks.begin() + row);
  emitEdit(tr("Delete bookmark"));
}

void RenderPanel::showState(const VisualState& state) {
  state_ = state;
  showing_ = true;
  for (std::size_t i = 0; i < kModes.size(); ++i) {
    if (kModes[i] == state.renderMode) mode_->setCurrentIndex(static_cast<int>(i));
  }
  shading_->setChecked(state.gradientShading);
  int background = static_cast<int>(kBackgrounds.size());
  for (std::size_t i = 0; i < kBackgrounds.size(); ++i) {
    if (kBackgrounds[i].color == state.background) background = static_cast<int>(i);
  }
  background_->setCurrentIndex(background);
  const int row = bookmarks_->currentRow();
  bookmarks_->clear();
  for (const CameraBookmark& bookmark : state.cameraBookmarks) {
    auto* item = new QListWidgetItem(QString::fromStdString(bookmark.name), bookmarks_);
    item->setFlags(item->flags() | Qt::ItemIsEditable);
  }
  bookmarks_->setCurrentRow(std::min(row, bookmarks_->count() - 1));
  showing_ = false;
}

void RenderPanel::emitEdit(const QString& description) {
  emit edited(state_, description, EditId::kNone, 0);
}

}  // namespace diaphane::ui
