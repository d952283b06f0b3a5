#include "CasePanel.h"

#include <QHeaderView>
#include <QLineEdit>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "model/Case.h"

namespace diaphane::ui {
namespace {

QColor toQColor(const glm::vec3& color) {
  return QColor::fromRgbF(color.r, color.g, color.b);
}

}  // namespace

CasePanel::CasePanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  metadata_ = new QTreeWidget(this);
  metadata_->setObjectName(QStringLiteral("caseMetadata"));
  metadata_->setHeaderLabels({tr("Field"), tr("Value")});
  metadata_->setRootIsDecorated(false);
  filter_ = new QLineEdit(this);
  filter_->setObjectName(QStringLiteral("segmentFilter"));
  filter_->setPlaceholderText(tr("Filter segments"));
  filter_->setClearButtonEnabled(true);
  segments_ = new QTreeWidget(this);
  segments_->setObjectName(QStringLiteral("segmentList"));
  segments_->setHeaderLabels({tr("Segment"), tr("Triangles")});
  segments_->setRootIsDecorated(false);
  segments_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
  layout->addWidget(metadata_, 1);
  layout->addWidget(filter_);
  layout->addWidget(segments_, 2);
  connect(filter_, &QLineEdit::textChanged, this, &CasePanel::applyFilter);
}

void CasePanel::setCase(const Case* shownCase) {
  metadata_->clear();
  segments_->clear();
  if (shownCase == nullptr) return;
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
  add(tr("Dimensions"), QStringLiteral("%1 × %2 × %3").arg(dims.x).arg(dims.y).arg(dims.z).toStdString());
  add(tr("Spacing (mm)"), QStringLiteral("%1 × %2 × %3")
                              .arg(spacing.x, 0, 'f', 3).arg(spacing.y, 0, 'f', 3)
                              .arg(spacing.z, 0, 'f', 3).toStdString());
  metadata_->resizeColumnToContents(0);
}

void CasePanel::fillSegments(const Case& shownCase) {
  for (std::size_t i = 0; i < shownCase.segments.size(); ++i) {
    const Segment& segment = shownCase.segments[i];
    const auto triangles = segment.mesh ? segment.mesh->triangleCount() : 0;
    auto* item = new QTreeWidgetItem(
        segments_, {QString::fromStdString(segment.name), QString::number(triangles)});
    const glm::vec3 color = i < shownCase.visualState.segments.size()
                                ? shownCase.visualState.segments[i].color
                                : segment.defaultColor;
    item->setData(0, Qt::DecorationRole, toQColor(color));
    item->setTextAlignment(1, Qt::AlignRight | Qt::AlignVCenter);
  }
}

void CasePanel::applyFilter(const QString& text) {
  for (int i = 0; i < segments_->topLevelItemCount(); ++i) {
    QTreeWidgetItem* item = segments_->topLevelItem(i);
    item->setHidden(!item->text(0).contains(text, Qt::CaseInsensitive));
  }
}

}  // namespace diaphane::ui
