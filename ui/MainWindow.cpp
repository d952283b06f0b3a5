#include "MainWindow.h"

#include <QApplication>
#include <QDockWidget>
#include <QFileDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressDialog>
#include <QCloseEvent>
#include <QSplitter>
#include <QUndoStack>
#include <QUndoView>
#include <QStatusBar>
#include <cstdio>

#include "CaseLoadTask.h"
#include "CasePanel.h"
#include "DiagnosticText.h"
#include "RenderView.h"
#include "SliceView.h"
#include "ViewControlsPanel.h"
#include "VisualStateCommand.h"
#include "io/CaseFile.h"
#include "model/LoadError.h"

namespace diaphane::ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("Diaphane"));
  auto* views = new QSplitter(Qt::Horizontal, this);
  renderView_ = new RenderView(views);
  sliceView_ = new SliceView(views);
  views->addWidget(renderView_);
  views->addWidget(sliceView_);
  views->setStretchFactor(0, 3);
  views->setStretchFactor(1, 2);
  setCentralWidget(views);
  connect(renderView_, &RenderView::frameRendered, this, &MainWindow::showFrameStatistics);
  undoStack_ = new QUndoStack(this);
  connect(undoStack_, &QUndoStack::cleanChanged, this, [this](bool clean) { setWindowModified(!clean); });
  createDocks();
  createMenus();
  statusBar()->showMessage(tr("No case open"));
  resize(1280, 800);
}

MainWindow::~MainWindow() = default;

void MainWindow::createDocks() {
  casePanel_ = new CasePanel(this);
  auto* dock = new QDockWidget(tr("Case"), this);
  dock->setObjectName(QStringLiteral("caseDock"));
  dock->setWidget(casePanel_);
  casePanel_->setMinimumWidth(340);
  addDockWidget(Qt::LeftDockWidgetArea, dock);
  viewControls_ = new ViewControlsPanel(this);
  viewControls_->setEnabled(false);
  connect(viewControls_, &ViewControlsPanel::edited, this, &MainWindow::pushEdit);
  auto* viewDock = new QDockWidget(tr("View"), this);
  viewDock->setObjectName(QStringLiteral("viewDock"));
  viewDock->setWidget(viewControls_);
  addDockWidget(Qt::LeftDockWidgetArea, viewDock);
  auto* historyDock = new QDockWidget(tr("History"), this);
  historyDock->setObjectName(QStringLiteral("historyDock"));
  auto* history = new QUndoView(undoStack_, historyDock);
  history->setObjectName(QStringLiteral("history"));
  history->setEmptyLabel(tr("Opened"));
  historyDock->setWidget(history);
  addDockWidget(Qt::LeftDockWidgetArea, historyDock);
}

void MainWindow::pushEdit(const VisualState& after, const QString& description, int editId,
                          int editSerial) {
  if (!case_) return;
  undoStack_->push(new VisualStateCommand(description, case_->visualState, after,
                                          [this](const VisualState& state) { applyVisualState(state); },
                                          editId, editSerial));
}

void MainWindow::applyVisualState(const VisualState& state) {
  if (!case_) return;
  case_->visualState = state;
  viewControls_->showState(state);
  sliceView_->refresh();
  renderView_->update();
}

// Unsaved changes are never lost silently: the window asks before it closes.
void MainWindow::closeEvent(QCloseEvent* event) {
  if (undoStack_->isClean() || !case_) {
    event->accept();
    return;
  }
  const auto answer = QMessageBox::question(
      this, tr("Unsaved changes"), tr("The case has changes that are not saved. Save them first?"),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Cancel) {
    event->ignore();
    return;
  }
  if (answer == QMessageBox::Save) {
    saveCaseAs();
    if (!undoStack_->isClean()) {
      event->ignore();  // the save was cancelled or failed
      return;
    }
  }
  event->accept();
}

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open files..."), QKeySequence::Open, this, &MainWindow::chooseFiles);
  file->addAction(tr("Open &DICOM folder..."), this, &MainWindow::chooseDicomFolder);
  file->addAction(tr("Save case &as..."), QKeySequence::SaveAs, this, &MainWindow::saveCaseAs);
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = undoStack_->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  edit->addAction(undo);
  QAction* redo = undoStack_->createRedoAction(this, tr("&Redo"));
  redo->setShortcuts({QKeySequence(QStringLiteral("Ctrl+Shift+Z")), QKeySequence::Redo});
  edit->addAction(redo);
}

void MainWindow::chooseFiles() {
  const QStringList paths = QFileDialog::getOpenFileNames(
      this, tr("Open case, volume, meshes or segmentation"), QString(),
      tr("Supported files (*.json *.nii *.nii.gz *.nrrd *.nhdr *.mha *.mhd *.vti *.dcm *.stl *.ply "
         "*.vtk *.vtp *.obj *.gltf *.glb);;All files (*)"));
  if (!paths.isEmpty()) openPaths(paths);
}

void MainWindow::chooseDicomFolder() {
  const QString folder = QFileDialog::getExistingDirectory(this, tr("Open DICOM folder"));
  if (!folder.isEmpty()) openPaths({folder});
}

void MainWindow::saveCaseAs() {
  if (!case_) return;
  const QString path = QFileDialog::getSaveFileName(this, tr("Save case"), QString(),
                                                    tr("Diaphane case (*.diaphane.json)"));
  if (path.isEmpty()) return;
  try {
    CaseFile::write(*case_, path.toStdString());
    undoStack_->setClean();
    statusBar()->showMessage(tr("Saved %1").arg(path));
  } catch (const LoadError& error) {
    QMessageBox::warning(this, tr("Cannot save the case"), DiagnosticText::describe(error.diagnostic()));
  }
}

void MainWindow::openPaths(const QStringList& paths, bool quiet) {
  if (task_ != nullptr || paths.isEmpty()) return;
  quiet_ = quiet;
  lastError_.clear();
  task_ = new CaseLoadTask(paths, this);
  connect(task_, &CaseLoadTask::loaded, this, &MainWindow::onLoaded);
  connect(task_, &CaseLoadTask::failed, this, &MainWindow::onFailed);
  if (!quiet_) {
    progress_ = new QProgressDialog(tr("Loading %1...").arg(paths.join(QStringLiteral(", "))),
                                    tr("Cancel"), 0, 100, this);
    progress_->setWindowModality(Qt::WindowModal);
    progress_->setMinimumDuration(300);
    connect(task_, &CaseLoadTask::progressed, progress_, &QProgressDialog::setValue);
    connect(progress_, &QProgressDialog::canceled, task_, &CaseLoadTask::cancel);
  }
  statusBar()->showMessage(tr("Loading..."));
  task_->start();
}

void MainWindow::onLoaded(std::shared_ptr<Case> loadedCase, std::vector<Diagnostic> warnings) {
  finishTask();
  setCase(std::move(loadedCase));
  for (const Diagnostic& warning : warnings) {
    std::fprintf(stderr, "%s\n", describe(warning).c_str());
  }
  statusBar()->showMessage(warnings.empty() ? tr("Case loaded")
                                            : tr("Case loaded with %n warning(s)", nullptr,
                                                 static_cast<int>(warnings.size())));
  emit loadFinished(true);
}

void MainWindow::onFailed(const Diagnostic& error) {
  finishTask();
  lastError_ = DiagnosticText::describe(error);
  std::fprintf(stderr, "%s\n", describe(error).c_str());
  statusBar()->showMessage(error.code == DiagnosticCode::Cancelled ? tr("Loading cancelled")
                                                                   : tr("Loading failed"));
  if (!quiet_ && error.code != DiagnosticCode::Cancelled) {
    QMessageBox::warning(this, tr("Cannot open"), lastError_);
  }
  emit loadFinished(false);
}

void MainWindow::finishTask() {
  if (progress_ != nullptr) {
    progress_->deleteLater();
    progress_ = nullptr;
  }
  if (task_ != nullptr) {
    task_->wait(-1);
    task_->deleteLater();
    task_ = nullptr;
  }
}

void MainWindow::setCase(std::shared_ptr<Case> loadedCase) {
  case_ = std::move(loadedCase);
  casePanel_->setCase(case_.get());
  sliceView_->setCase(case_.get());
  renderView_->setCase(case_.get());
  undoStack_->clear();
  viewControls_->setEnabled(case_ != nullptr);
  if (case_) viewControls_->showState(case_->visualState);
  setWindowTitle(case_ && !case_->name.empty()
                     ? tr("%1[*] - Diaphane").arg(QString::fromStdString(case_->name))
                     : tr("Diaphane"));
}

void MainWindow::showFrameStatistics(const render::FrameStatistics& statistics) {
  if (task_ != nullptr) return;  // the loading message stays
  if (statistics.fallbackActive) {
    // Never silent: the node budget was too small and whole segments were left out.
    statusBar()->showMessage(tr("Too many transparent layers for the GPU memory budget: %n segment(s) "
                                "not drawn", nullptr, static_cast<int>(statistics.omittedSegments.size())));
    return;
  }
  if (statistics.pixelsPastLayerLimit > 0) {
    statusBar()->showMessage(tr("%n pixel(s) with more than 4096 layers: the deepest may be missing",
                                nullptr, static_cast<int>(statistics.pixelsPastLayerLimit)));
    return;
  }
  statusBar()->showMessage(tr("%1 fragments, up to %2 per pixel, %3 ms")
                               .arg(statistics.fragments)
                               .arg(statistics.maxListLength)
                               .arg(statistics.totalGpuMs, 0, 'f', 0));
}

}  // namespace diaphane::ui
