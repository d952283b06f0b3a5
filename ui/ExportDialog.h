#pragma once
// Asks which view to export, at what size, and with which captions.
#include <QDialog>

#include "ui/ExportOptions.h"

class QCheckBox;
class QComboBox;
class QSpinBox;

namespace diaphane::ui {

class ExportDialog : public QDialog {
  Q_OBJECT
 public:
  ExportDialog(const ExportOptions& initial, QWidget* parent = nullptr);
  [[nodiscard]] ExportOptions options() const;

 private:
  QComboBox* view_ = nullptr;
  QSpinBox* width_ = nullptr;
  QSpinBox* height_ = nullptr;
  QCheckBox* patientText_ = nullptr;
  QCheckBox* mark_ = nullptr;
};

}  // namespace diaphane::ui
