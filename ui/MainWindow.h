#pragma once
// The workstation window. This first version shows the loaded case: its metadata and segments
// in the case panel, and an axial slice view with windowing.
#include <QMainWindow>
#include <memory>

#include "model/Case.h"

namespace diaphane::ui {

class CasePanel;
class SliceView;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  void setCase(std::shared_ptr<Case> loadedCase);
  [[nodiscard]] const Case* currentCase() const { return case_.get(); }

 private:
  std::shared_ptr<Case> case_;
  CasePanel* casePanel_ = nullptr;
  SliceView* sliceView_ = nullptr;
};

}  // namespace diaphane::ui
