#include "ui/CasePanel.h"

#include <QColorDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPixmap>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QToolButton>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <cmath>

#include "model/Case.h"
#include "ui/EditId.h"

namespace diaphane::ui {
namespace {

constexpr int kSwatchSize = 14;

QColor toQColor(const glm::vec3& color) { return QColor::fromRgbF(color.r, color.g, color.b); }

QIcon swatchIcon(const glm::vec3& color) {
  QPixmap pixmap(kSwatchSize, kSwatchSize);
  pixmap.fill(toQColor(color));
  return QIcon(pixmap);
}

int sliderValue(float opacity) { return static_cast<int>(std::lround(opacity * 100.0F)); }

}  // namespace

CasePanel::CasePanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("casePanel"));
  auto* layout = new QVBoxLayout(this);
  metadata_ = new QTreeWidget(this);
  metadata_->setObjectName(QStringLiteral("caseMetadata"));
  metadata_->setHeaderLabels({tr("Field"), tr("Value")});
  metadata_->setRootIsDecorated(false);
  segments_ = new QTreeWidget(this);
  segments_->setObjectName(QStringLiteral("segmentList"));
  segments_->setHeaderLabels({tr("Segment"), QString(), tr("Opacity"), tr("Triangles")});
  segments_->setRootIsDecorated(false);
  segments_->setUniformRowHeights(true);
  segments_->header()->setStretchLastSection(false);
  segments_->header()->setSectionResizeMode(kNameColumn, QHeaderView::Stretch);
  segments_->header()->setSectionResizeMode(kColorColumn, QHeaderView::Fixed);
  segments_->header()->resizeSection(kColorColumn, 28);
  segments_->header()->resizeSection(kOpacityColumn, 90);
  segments_->header()->setSectionResizeMode(kTrianglesColumn, QHeaderView::ResizeToContents);
  layout->addWidget(metadata_, 1);
  layout->addWidget(buildSegmentTools());
  layout->addWidget(segments_, 3);
  layout->addWidget(summary_);
  connect(segments_, &QTreeWidget::itemChanged, this, &CasePanel::onItemChanged);
  connect(segments_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
    if (!showing_ && item != nullptr)
      emit segmentSelected(item->data(kNameColumn, Qt::UserRole).toInt());
  });
}

QWidget* CasePanel::buildSegmentTools() {
  auto* tools = new QWidget(this);
  auto* row = new QHBoxLayout(tools);
  row->setContentsMargins(0, 0, 0, 0);
  filter_ = new QLineEdit(tools);
  filter_->setObjectName(QStringLiteral("segmentFilter"));
  filter_->setPlaceholderText(tr("Filter segments"));
  filter_->setClearButtonEnabled(true);
  connect(filter_, &QLineEdit::textChanged, this, &CasePanel::applyFilter);
  auto* showAll = new QPushButton(tr("Show"), tools);
  showAll->setObjectName(QStringLiteral("showListedSegments"));
  showAll->setToolTip(tr("Show every segment in the list"));
  connect(showAll, &QPushButton::clicked, this, [this] { setListedVisible(true); });
  auto* hideAll = new QPushButton(tr("Hide"), tools);
  hideAll->setObjectName(QStringLiteral("hideListedSegments"));
  hideAll->setToolTip(tr("Hide every segment in the list"));
  connect(hideAll, &QPushButton::clicked, this, [this] { setListedVisible(false); });
  summary_ = new QLabel(tools);
  summary_->setObjectName(QStringLiteral("segmentSummary"));
  // The panel's width is the user's: the filter box may not widen the dock.
  filter_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  filter_->setMinimumWidth(80);
  row->addWidget(filter_, 1);
  row->addWidget(showAll);
  row->addWidget(hideAll);
  return tools;
}

void CasePanel::setCase(const Case* shownCase) {
  case_ = shownCase;
  showing_ = true;
  metadata_->clear();
  segments_->clear();
  showing_ = false;
  if (shownCase == nullptr) return;
  state_ = shownCase->visualState;
  fillMetadata(*shownCase);
  fillSegments(*shownCase);
  applyFilter(filter_->text());
}

void CasePanel::fillMetadata(const Case& shownCase) {
  if (!shownCase.volume) return;
  const Volume& volume = *shownCase.volume;
  const VolumeInfo& info = volume.info;
  const auto add = [this](const QString& field, const std::string& value) {
    if (!value.empty()) new QTreeWidgetItem(metadata_, {field, QString::fromStdString(value)});
  };
  add(tr("Patient"), info.patientName);
  add(tr("Patient ID"), info.patientId);
  add(tr("Study"), info.studyDescription);
  add(tr("Study date"), info.studyDate);
  add(tr("Series"), info.seriesDescription);
  add(tr("Modality"), info.modality);
  add(tr("Manufacturer"), info.manufacturer);
  add(tr("Format"), info.sourceFormat);
  const glm::ivec3 dims = volume.dimensions();
  const glm::dvec3 spacing = volume.spacing();
  add(tr("Dimensions"),
      QStringLiteral("%1 × %2 × %3").arg(dims.x).arg(dims.y).arg(dims.z).toStdString());
  add(tr("Spacing (mm)"), QStringLiteral("%1 × %2 × %3")
                              .arg(spacing.x, 0, 'f', 3)
                              .arg(spacing.y, 0, 'f', 3)
                              .arg(spacing.z, 0, 'f', 3)
                              .toStdString());
  metadata_->resizeColumnToContents(0);
}

void CasePanel::fillSegments(const Case& shownCase) {
  showing_ = true;
  for (std::size_t i = 0; i < shownCase.segments.size(); ++i) {
    const Segment& segment = shownCase.segments[i];
    const auto triangles = segment.mesh ? segment.mesh->triangleCount() : 0;
    auto* item = new QTreeWidgetItem(segments_, {QString::fromStdString(segment.name), QString(),
                                                 QString(), QString::number(triangles)});
    item->setData(kNameColumn, Qt::UserRole, static_cast<int>(i));
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setTextAlignment(kTrianglesColumn, Qt::AlignRight | Qt::AlignVCenter);
    const int index = static_cast<int>(i);
    segments_->setItemWidget(item, kColorColumn, makeSwatch(index));
    segments_->setItemWidget(item, kOpacityColumn, makeOpacitySlider(index));
  }
  showing_ = false;
  showState(shownCase.visualState);
}

QToolButton* CasePanel::makeSwatch(int index) {
  auto* swatch = new QToolButton(segments_);
  swatch->setObjectName(QStringLiteral("segmentColor%1").arg(index));
  swatch->setAutoRaise(true);
  swatch->setToolTip(tr("Choose the colour of %1").arg(segmentName(index)));
  connect(swatch, &QToolButton::clicked, this, [this, index] { chooseColor(index); });
  return swatch;
}

QSlider* CasePanel::makeOpacitySlider(int index) {
  auto* slider = new QSlider(Qt::Horizontal, segments_);
  slider->setObjectName(QStringLiteral("segmentOpacity%1").arg(index));
  slider->setRange(0, 100);
  slider->setToolTip(tr("Opacity of %1").arg(segmentName(index)));
  connect(slider, &QSlider::sliderPressed, this,
          [this] { editSerial_ = EditId::nextEditSerial(); });
  connect(slider, &QSlider::valueChanged, this, [this, index, slider](int value) {
    if (showing_ || case_ == nullptr) return;
    VisualState after = state_;
    after.segments[static_cast<std::size_t>(index)].opacity = static_cast<float>(value) / 100.0F;
    emitEdit(after, tr("Opacity of %1").arg(segmentName(index)),
             slider->isSliderDown() ? EditId::kSegmentOpacity : EditId::kNone);
  });
  return slider;
}

QString CasePanel::segmentName(int index) const {
  if (case_ == nullptr || index < 0 || index >= static_cast<int>(case_->segments.size())) return {};
  return QString::fromStdString(case_->segments[static_cast<std::size_t>(index)].name);
}

void CasePanel::showState(const VisualState& state) {
  state_ = state;
  showing_ = true;
  int shown = 0;
  for (int row = 0; row < segments_->topLevelItemCount(); ++row) {
    QTreeWidgetItem* item = segments_->topLevelItem(row);
    const auto index = static_cast<std::size_t>(item->data(kNameColumn, Qt::UserRole).toInt());
    if (index >= state.segments.size()) continue;
    const SegmentAppearance& look = state.segments[index];
    item->setCheckState(kNameColumn, look.visible ? Qt::Checked : Qt::Unchecked);
    shown += look.visible ? 1 : 0;
    if (auto* swatch = qobject_cast<QToolButton*>(segments_->itemWidget(item, kColorColumn))) {
      swatch->setIcon(swatchIcon(look.color));
    }
    if (auto* slider = qobject_cast<QSlider*>(segments_->itemWidget(item, kOpacityColumn))) {
      // A slider being dragged keeps its position; the state follows it.
      if (!slider->isSliderDown()) slider->setValue(sliderValue(look.opacity));
    }
  }
  summary_->setText(tr("%1 of %2 shown").arg(shown).arg(segments_->topLevelItemCount()));
  showing_ = false;
}

void CasePanel::onItemChanged(QTreeWidgetItem* item, int column) {
  if (showing_ || case_ == nullptr || column != kNameColumn) return;
  const int index = item->data(kNameColumn, Qt::UserRole).toInt();
  VisualState after = state_;
  SegmentAppearance& look = after.segments[static_cast<std::size_t>(index)];
  const bool visible = item->checkState(kNameColumn) == Qt::Checked;
  if (visible == look.visible) return;
  look.visible = visible;
  emitEdit(after,
           visible ? tr("Show %1").arg(segmentName(index)) : tr("Hide %1").arg(segmentName(index)));
}

void CasePanel::chooseColor(int index) {
  if (case_ == nullptr) return;
  const Case* asked = case_;
  const glm::vec3 now = state_.segments[static_cast<std::size_t>(index)].color;
  const QColor chosen =
      QColorDialog::getColor(toQColor(now), this, tr("Colour of %1").arg(segmentName(index)));
  // The dialog runs its own event loop: a load may have replaced the case meanwhile.
  if (!chosen.isValid() || case_ != asked || index >= static_cast<int>(state_.segments.size()))
    return;
  VisualState after = state_;
  after.segments[static_cast<std::size_t>(index)].color = {static_cast<float>(chosen.redF()),
                                                           static_cast<float>(chosen.greenF()),
                                                           static_cast<float>(chosen.blueF())};
  if (after == state_) return;
  emitEdit(after, tr("Colour of %1").arg(segmentName(index)));
}

// One history entry for the whole list, so a filtered group can be shown or hidden at once.
void CasePanel::setListedVisible(bool visible) {
  if (case_ == nullptr) return;
  VisualState after = state_;
  for (int row = 0; row < segments_->topLevelItemCount(); ++row) {
    QTreeWidgetItem* item = segments_->topLevelItem(row);
    if (item->isHidden()) continue;
    after.segments[static_cast<std::size_t>(item->data(kNameColumn, Qt::UserRole).toInt())]
        .visible = visible;
  }
  if (after == state_) return;
  emitEdit(after, visible ? tr("Show listed segments") : tr("Hide listed segments"));
}

void CasePanel::emitEdit(const VisualState& after, const QString& description, int editId) {
  state_ = after;
  emit edited(after, description, editId, editSerial_);
}

void CasePanel::applyFilter(const QString& text) {
  for (int i = 0; i < segments_->topLevelItemCount(); ++i) {
    QTreeWidgetItem* item = segments_->topLevelItem(i);
    item->setHidden(!item->text(kNameColumn).contains(text, Qt::CaseInsensitive));
  }
}

void CasePanel::setSelectedSegment(int index) {
  showing_ = true;
  for (int row = 0; row < segments_->topLevelItemCount(); ++row) {
    QTreeWidgetItem* item = segments_->topLevelItem(row);
    if (item->data(kNameColumn, Qt::UserRole).toInt() != index) continue;
    segments_->setCurrentItem(item);
    segments_->scrollToItem(item);
  }
  if (index < 0) segments_->setCurrentItem(nullptr);
  showing_ = false;
}

int CasePanel::selectedSegment() const {
  const QTreeWidgetItem* item = segments_->currentItem();
  return item != nullptr ? item->data(kNameColumn, Qt::UserRole).toInt() : -1;
}

}  // namespace diaphane::ui
