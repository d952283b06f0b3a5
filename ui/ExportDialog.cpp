#include "ui/ExportDialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QSpinBox>

namespace diaphane::ui {
namespace {

// The largest side we offer: 8K, within the GL limits of any GL 4.5 implementation.
constexpr int kMaximumSide = 8192;

QSpinBox* sideBox(int value, QWidget* parent) {
  auto* box = new QSpinBox(parent);
  box->setRange(16, kMaximumSide);
  box->setValue(value);
  box->setSuffix(QStringLiteral(" px"));
  return box;
}

}  // namespace

ExportDialog::ExportDialog(const ExportOptions& initial, QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Export image"));
  view_ = new QComboBox(this);
  view_->setObjectName(QStringLiteral("exportView"));
  view_->addItems({tr("3D view"), tr("Axial"), tr("Coronal"), tr("Sagittal")});
  view_->setCurrentIndex(static_cast<int>(initial.view));
  width_ = sideBox(initial.size.width(), this);
  width_->setObjectName(QStringLiteral("exportWidth"));
  height_ = sideBox(initial.size.height(), this);
  height_->setObjectName(QStringLiteral("exportHeight"));
  patientText_ = new QCheckBox(tr("Patient and study text"), this);
  patientText_->setObjectName(QStringLiteral("exportPatientText"));
  patientText_->setChecked(initial.patientText);
  mark_ = new QCheckBox(tr("\"Not for diagnostic use\" mark"), this);
  mark_->setObjectName(QStringLiteral("exportMark"));
  mark_->setChecked(initial.notForDiagnosticUseMark);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* form = new QFormLayout(this);
  form->addRow(tr("View"), view_);
  form->addRow(tr("Width"), width_);
  form->addRow(tr("Height"), height_);
  form->addRow(QString(), patientText_);
  form->addRow(QString(), mark_);
  form->addRow(buttons);
}

ExportOptions ExportDialog::options() const {
  ExportOptions options;
  options.view = static_cast<ExportOptions::View>(view_->currentIndex());
  options.size = QSize(width_->value(), height_->value());
  options.patientText = patientText_->isChecked();
  options.notForDiagnosticUseMark = mark_->isChecked();
  return options;
}

}  // namespace diaphane::ui
