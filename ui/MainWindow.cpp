#include "MainWindow.h"

#include <QDockWidget>

#include "CasePanel.h"
#include "SliceView.h"

namespace diaphane::ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("Diaphane"));
  sliceView_ = new SliceView(this);
  setCentralWidget(sliceView_);
  casePanel_ = new CasePanel(this);
  auto* dock = new QDockWidget(tr("Case"), this);
  dock->setObjectName(QStringLiteral("caseDock"));
  dock->setWidget(casePanel_);
  addDockWidget(Qt::LeftDockWidgetArea, dock);
  resize(1200, 800);
}

void MainWindow::setCase(std::shared_ptr<Case> loadedCase) {
  case_ = std::move(loadedCase);
  casePanel_->setCase(case_.get());
  sliceView_->setCase(case_.get());
  if (case_ && !case_->name.empty()) {
    setWindowTitle(tr("%1 - Diaphane").arg(QString::fromStdString(case_->name)));
  }
}

}  // namespace diaphane::ui
