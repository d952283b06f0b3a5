#include "ui/MainWindow.h"

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressDialog>
#include <QStatusBar>
#include <QUndoStack>
#include <QUndoView>
#include <algorithm>
#include <cstdio>
#include <utility>

#include "io/CaseFile.h"
#include "io/InputClassifier.h"
#include "model/LoadError.h"
#include "ui/AboutBox.h"
#include "ui/CaseAutosave.h"
#include "ui/CaseLoadTask.h"
#include "ui/CasePanel.h"
#include "ui/DiagnosticText.h"
#include "ui/EditId.h"
#include "ui/ExportAnnotation.h"
#include "ui/ExportDialog.h"
#include "ui/FrameStatusText.h"
#include "ui/HeadsetSupport.h"
#include "ui/Language.h"
#include "ui/RecentFiles.h"
#include "ui/RecoverableAutosave.h"
#include "ui/RecoveryPrompt.h"
#include "ui/RenderPanel.h"
#include "ui/RenderView.h"
#include "ui/SliceView.h"
#include "ui/ViewGrid.h"
#include "ui/VisualStateCommand.h"
#include "ui/VolumePanel.h"

namespace diaphane::ui {
namespace {

constexpr std::array<SliceOrientation, 3> kOrientations{
    SliceOrientation::Axial, SliceOrientation::Coronal, SliceOrientation::Sagittal};

constexpr int kFrameLabelWidth = 720;

// The case file a lone opened path stands for: itself, or the one case file of a folder; empty
// when it is no case (or a folder with several, which the load reports).
QString caseFileOf(const QStringList& paths) {
  if (paths.size() != 1 ||
      InputClassifier::classify(paths.first().toStdString()) != InputKind::CaseFile)
    return {};
  const std::vector<std::string> inFolder =
      InputClassifier::caseFilesIn(paths.first().toStdString());
  if (inFolder.empty()) return paths.first();
  return inFolder.size() == 1 ? QString::fromStdString(inFolder.front()) : QString();
}

QDockWidget* makeDock(const QString& title, const QString& name, QWidget* content,
                      QMainWindow* window) {
  auto* dock = new QDockWidget(title, window);
  dock->setObjectName(name);
  dock->setWidget(content);
  return dock;
}

// Whether the slice views show anything that changed between two states.
bool slicesChanged(const VisualState& before, const VisualState& after) {
  return before.windowing != after.windowing || before.segments != after.segments ||
         before.roi != after.roi;
}

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  undoStack_ = new QUndoStack(this);
  connect(undoStack_, &QUndoStack::cleanChanged, this,
          [this](bool clean) { setWindowModified(!clean); });
  autosave_ = new CaseAutosave(
      undoStack_, [this] { return case_.get(); }, this);
  connect(autosave_, &CaseAutosave::failed, this, [this](const QString& message) {
    statusBar()->showMessage(tr("Autosave failed: %1").arg(message));
  });
  recentFiles_ = new RecentFiles(this);
  connect(recentFiles_, &RecentFiles::openRequested, this,
          [this](const QStringList& paths) { openPaths(paths); });
  createViews();
  createDocks();
  createMenus();
  frameLabel_ = new QLabel(this);
  frameLabel_->setObjectName(QStringLiteral("frameStatus"));

  readoutLabel_ = new QLabel(this);
  readoutLabel_->setObjectName(QStringLiteral("cursorReadout"));
  statusBar()->addPermanentWidget(readoutLabel_);
  statusBar()->addPermanentWidget(frameLabel_);
  statusBar()->showMessage(tr("No case open"));
  setAcceptDrops(true);
  updateTitle();
  resize(1400, 900);
}

MainWindow::~MainWindow() {
  // The autosave goes with the window; it must not look at a case that is already gone.
  delete autosave_;
  autosave_ = nullptr;
}

void MainWindow::createViews() {
  renderView_ = new RenderView(this);
  connect(renderView_, &RenderView::frameRendered, this, &MainWindow::showFrameStatistics);
  connect(renderView_, &RenderView::refining, this, &MainWindow::showRefinement);
  connect(renderView_, &RenderView::cameraEdited, this, &MainWindow::pushCameraEdit);
  // The view's own label stays over the frame; the status bar repeats a new warning once.
  connect(renderView_, &RenderView::gpuWarningChanged, this, [this](const QString& warning) {
    if (!warning.isEmpty()) statusBar()->showMessage(warning);
  });
  connect(renderView_, &RenderView::segmentPicked, this, &MainWindow::onSegmentPicked);
  connect(renderView_, &RenderView::headsetEnded, this, &MainWindow::onHeadsetEnded);
  connect(renderView_, &RenderView::headsetRoiMoved, this, &MainWindow::moveRoiFromHeadset);
  connect(renderView_, &RenderView::headsetHidSegment, this,
          [this](int segment) { setSegmentVisible(segment, false); });
  connect(renderView_, &RenderView::headsetUndoRequested, undoStack_, &QUndoStack::undo);
  connect(renderView_, &RenderView::hideSegmentRequested, this,
          [this](int segment) { setSegmentVisible(segment, false); });
  const auto pushContinuousEdit =
      qOverload<const VisualState&, const QString&, int, int>(&MainWindow::pushEdit);
  std::array<QWidget*, 3> slices{};
  for (std::size_t i = 0; i < kOrientations.size(); ++i) {
    SliceView* view = new SliceView(kOrientations[i], this);
    connect(view, &SliceView::crosshairChanged, this, &MainWindow::setCrosshair);
    connect(view, &SliceView::edited, this, pushContinuousEdit);
    connect(view, &SliceView::hovered, this,
            [this](const QString& text) { readoutLabel_->setText(text); });
    sliceViews_[i] = view;
    slices[i] = view;
  }
  viewGrid_ = new ViewGrid(renderView_, slices, this);
  setCentralWidget(viewGrid_);
}

void MainWindow::createDocks() {
  casePanel_ = new CasePanel(this);
  casePanel_->setMinimumWidth(340);
  addDockWidget(Qt::LeftDockWidgetArea,
                makeDock(tr("Case"), QStringLiteral("caseDock"), casePanel_, this));
  volumePanel_ = new VolumePanel(this);
  volumePanel_->setEnabled(false);
  addDockWidget(Qt::RightDockWidgetArea,
                makeDock(tr("Volume"), QStringLiteral("volumeDock"), volumePanel_, this));
  renderPanel_ = new RenderPanel(this);
  renderPanel_->setEnabled(false);
  auto* volumeDock = findChild<QDockWidget*>(QStringLiteral("volumeDock"));
  auto* renderDock = makeDock(tr("Render"), QStringLiteral("renderDock"), renderPanel_, this);
  addDockWidget(Qt::RightDockWidgetArea, renderDock);
  auto* history = new QUndoView(undoStack_, this);
  history->setObjectName(QStringLiteral("history"));
  history->setEmptyLabel(tr("Opened"));
  // Every entry is one line of text: with uniform sizes the list measures one row instead of all
  // of them on each edit, so an edit costs the same however long the history is.
  history->setUniformItemSizes(true);
  auto* historyDock = makeDock(tr("History"), QStringLiteral("historyDock"), history, this);
  addDockWidget(Qt::LeftDockWidgetArea, historyDock);
  tabifyDockWidget(renderDock, historyDock);
  // The volume tools are the tallest; the render settings and the history share the rest.
  resizeDocks({volumeDock, renderDock}, {640, 260}, Qt::Vertical);
  resizeDocks({volumeDock}, {380}, Qt::Horizontal);
  connectPanels();
}

void MainWindow::connectPanels() {
  // The edits of a panel or a view may be continuous (they carry their EditId and serial).
  const auto pushContinuousEdit =
      qOverload<const VisualState&, const QString&, int, int>(&MainWindow::pushEdit);
  connect(casePanel_, &CasePanel::edited, this, pushContinuousEdit);
  connect(casePanel_, &CasePanel::segmentSelected, this, &MainWindow::selectSegment);
  connect(volumePanel_, &VolumePanel::edited, this, pushContinuousEdit);
  connect(renderPanel_, &RenderPanel::edited, this, pushContinuousEdit);
  connect(renderPanel_, &RenderPanel::addBookmarkRequested, this, &MainWindow::addBookmark);
  connect(renderPanel_, &RenderPanel::goToBookmarkRequested, this, &MainWindow::goToBookmark);
  connect(renderPanel_, &RenderPanel::samplingChanged, this, &MainWindow::setSampling);
  connect(renderPanel_, &RenderPanel::stereoChanged, renderView_, &RenderView::setStereo);
  connect(renderPanel_, &RenderPanel::stereoChanged, this,
          [this](render::StereoMode mode) { showStereoInMenu(mode); });
  renderView_->setStereo(renderPanel_->stereoMode(), renderPanel_->interpupillaryMm());
}

void MainWindow::createMenus() {
  createFileMenu();
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = undoStack_->createUndoAction(edit, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  edit->addAction(undo);
  QAction* redo = undoStack_->createRedoAction(edit, tr("&Redo"));
  redo->setShortcuts({QKeySequence(QStringLiteral("Ctrl+Shift+Z")), QKeySequence::Redo});
  edit->addAction(redo);
  createViewMenu();
  createHelpMenu();
}

void MainWindow::createFileMenu() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open files..."), QKeySequence::Open, this, &MainWindow::chooseFiles);
  file->addAction(tr("Open &DICOM folder..."), this, &MainWindow::chooseDicomFolder);
  recentMenu_ = file->addMenu(tr("Open &recent"));
  recentMenu_->setObjectName(QStringLiteral("recentMenu"));
  connect(recentMenu_, &QMenu::aboutToShow, this, [this] { recentFiles_->fillMenu(recentMenu_); });
  file->addSeparator();
  file->addAction(tr("&Save case"), QKeySequence::Save, this, [this] { save(); });
  file->addAction(tr("Save case &as..."), QKeySequence::SaveAs, this, [this] { saveCaseAs(); });
  file->addAction(tr("&Export image..."), QKeySequence(QStringLiteral("Ctrl+E")), this,
                  &MainWindow::chooseExport);
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
}

void MainWindow::createViewMenu() {
  QMenu* view = menuBar()->addMenu(tr("&View"));
  auto* layouts = new QActionGroup(view);  // dies with the menu when it is rebuilt
  layoutActions_.clear();
  const std::array<QString, 3> layoutNames{tr("3D only"), tr("2 × 2"), tr("3D with three slices")};
  for (int i = 0; i < 3; ++i) {
    QAction* action = view->addAction(layoutNames[static_cast<std::size_t>(i)], this,
                                      [this, i] { setViewLayout(i); });
    action->setCheckable(true);
    action->setChecked(static_cast<int>(viewGrid_->layoutKind()) == i);
    action->setShortcut(QKeySequence(QStringLiteral("Ctrl+%1").arg(i + 1)));
    layouts->addAction(action);
    layoutActions_.push_back(action);
  }
  view->addSeparator();
  QMenu* standard = view->addMenu(tr("Standard &views"));
  const std::array<std::pair<QString, QString>, 6> named{
      {{QStringLiteral("anterior"), tr("Anterior")},
       {QStringLiteral("posterior"), tr("Posterior")},
       {QStringLiteral("left"), tr("Left")},
       {QStringLiteral("right"), tr("Right")},
       {QStringLiteral("superior"), tr("Superior")},
       {QStringLiteral("inferior"), tr("Inferior")}}};
  for (const auto& [name, label] : named) {
    standard->addAction(label, this,
                        [this, name, label] { renderView_->goToStandardView(name, label); });
  }
  view->addAction(tr("&Reset 3D view"), QKeySequence(Qt::Key_Home), this, [this] {
    renderView_->goToStandardView(QStringLiteral("anterior"), tr("Anterior"));
  });
  view->addSeparator();
  createStereoMenu(view);
  createHeadsetAction(view);
  view->addSeparator();
  QMenu* language = view->addMenu(tr("&Language"));
  language->setObjectName(QStringLiteral("languageMenu"));
  auto* languages = new QActionGroup(language);
  QAction* system =
      language->addAction(tr("System language"), this, [this] { setLanguage(QString()); });
  system->setCheckable(true);
  system->setChecked(Language::saved().isEmpty());
  languages->addAction(system);
  for (const Language::Choice& choice : Language::choices()) {
    QAction* action = language->addAction(choice.nativeName, this,
                                          [this, code = choice.code] { setLanguage(code); });
    action->setCheckable(true);
    action->setChecked(Language::saved() == choice.code);
    languages->addAction(action);
  }
  view->addSeparator();
  for (QDockWidget* dock : findChildren<QDockWidget*>()) view->addAction(dock->toggleViewAction());
}

// The same choice as the Render dock's stereo box, which keeps it: the menu only sets the box.
void MainWindow::createStereoMenu(QMenu* view) {
  QMenu* stereo = view->addMenu(tr("&Stereo"));
  stereo->setObjectName(QStringLiteral("stereoMenu"));
  auto* modes = new QActionGroup(stereo);
  stereoActions_.clear();
  const std::array<std::pair<render::StereoMode, QString>, 3> choices{
      {{render::StereoMode::Off, tr("&Off")},
       {render::StereoMode::SideBySide, tr("&Side by side")},
       {render::StereoMode::Anaglyph, tr("&Anaglyph (red-cyan)")}}};
  for (const auto& [mode, label] : choices) {
    QAction* action =
        stereo->addAction(label, this, [this, mode] { renderPanel_->setStereoMode(mode); });
    action->setCheckable(true);
    action->setData(static_cast<int>(mode));
    modes->addAction(action);
    stereoActions_.push_back(action);
  }
  showStereoInMenu(renderPanel_->stereoMode());
}

// The headset entry is enabled only where a session can start; its tooltip says why not. The
// check runs at start, and again when the View menu opens while the entry is disabled, so a
// runtime started later is found.
void MainWindow::createHeadsetAction(QMenu* view) {
  headsetAction_ = view->addAction(tr("&Headset (OpenXR)"));
  headsetAction_->setObjectName(QStringLiteral("headsetAction"));
  headsetAction_->setCheckable(true);
  headsetAction_->setChecked(renderView_->headsetActive());
  view->setToolTipsVisible(true);
  connect(headsetAction_, &QAction::triggered, this, &MainWindow::toggleHeadset);
  // Asked again only while unavailable: a runtime's probe loads its library (SteamVR's is large),
  // and one that went away since is reported when the session cannot start.
  connect(view, &QMenu::aboutToShow, this, [this] {
    if (!headsetAction_->isEnabled()) refreshHeadsetAction();
  });
  refreshHeadsetAction();
}

void MainWindow::refreshHeadsetAction() {
  if (headsetAction_ == nullptr || renderView_->headsetActive()) return;
  const HeadsetSupport::Availability support = HeadsetSupport::check();
  headsetAction_->setEnabled(support.available);
  headsetAction_->setToolTip(
      support.available ? tr("Shows the case in the headset and mirrors it here") : support.reason);
}

void MainWindow::toggleHeadset(bool on) {
  if (!on) {
    renderView_->stopHeadset();
    return;
  }
  const QString error = renderView_->startHeadset();
  if (error.isEmpty()) {
    statusBar()->showMessage(tr("Headset session started"));
    return;
  }
  headsetAction_->setChecked(false);
  statusBar()->showMessage(error);
  if (!quiet_) QMessageBox::warning(this, tr("Headset"), error);
}

void MainWindow::onHeadsetEnded(const QString& error) {
  if (headsetAction_ != nullptr) headsetAction_->setChecked(false);
  statusBar()->showMessage(error.isEmpty() ? tr("Headset session ended")
                                           : tr("Headset session ended: %1").arg(error));
  refreshHeadsetAction();
}

// One grab of the controllers is one history entry, as one drag of an ROI handle is.
void MainWindow::moveRoiFromHeadset(const RegionOfInterest& roi, bool newGrab) {
  if (!case_) return;
  if (newGrab) headsetGrabSerial_ = EditId::nextEditSerial();
  VisualState after = case_->visualState;
  after.roi = roi;
  pushEdit(after, tr("Move ROI (headset)"), EditId::kRoiHeadsetGrab, headsetGrabSerial_);
}

void MainWindow::showStereoInMenu(render::StereoMode mode) {
  for (QAction* action : stereoActions_)
    action->setChecked(action->data().toInt() == static_cast<int>(mode));
}

void MainWindow::createHelpMenu() {
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About Diaphane"), this,
                  [this] { AboutBox::show(this, renderView_->openGlDescription()); });
}

void MainWindow::setViewLayout(int layout) {
  viewGrid_->setLayoutKind(static_cast<ViewGrid::Layout>(layout));
  if (layout >= 0 && layout < static_cast<int>(layoutActions_.size())) {
    layoutActions_[static_cast<std::size_t>(layout)]->setChecked(true);
  }
}

void MainWindow::setLanguage(const QString& code) {
  Language::save(code);
  Language::apply(code);
}

void MainWindow::changeEvent(QEvent* event) {
  QMainWindow::changeEvent(event);
  if (event->type() == QEvent::LanguageChange) retranslate();
}

// The panels are built in code, so the simplest complete re-translation is to build the menus
// and docks again; the views, the case and the history stay as they are.
void MainWindow::retranslate() {
  const QList<QAction*> menus = menuBar()->actions();
  if (!menus.isEmpty() && menus.first()->text() == tr("&File")) return;  // already in this language
  const QByteArray layout = saveState();
  const int selected = casePanel_->selectedSegment();
  for (QDockWidget* dock : findChildren<QDockWidget*>()) {
    removeDockWidget(dock);
    delete dock;
  }
  // The menus own their actions and groups; deleting them leaves nothing connected behind.
  qDeleteAll(menuBar()->findChildren<QMenu*>(Qt::FindDirectChildrenOnly));
  menuBar()->clear();
  createDocks();
  createMenus();
  restoreState(layout);
  showCaseInPanels();
  casePanel_->setSelectedSegment(selected);
  volumePanel_->setSelectedSegment(selected);
  updateTitle();
  renderView_->refresh();
  for (SliceView* view : sliceViews_) view->update();
}

void MainWindow::updateTitle() {
  setWindowTitle(case_ && !case_->name.empty()
                     ? tr("%1[*] - Diaphane").arg(QString::fromStdString(case_->name))
                     : tr("Diaphane"));
}

void MainWindow::pushEdit(const VisualState& after, const QString& description, int editId,
                          int editSerial) {
  if (!case_ || after == case_->visualState) return;
  undoStack_->push(new VisualStateCommand(
      description, case_->visualState, after,
      [this](const VisualState& state) { applyVisualState(state); }, editId, editSerial));
}

// A one-off edit (a click, a menu entry): it never merges with another.
void MainWindow::pushEdit(const VisualState& after, const QString& description) {
  pushEdit(after, description, EditId::kNone, 0);
}

void MainWindow::pushCameraEdit(const Camera& camera, const QString& description, int editId,
                                int editSerial) {
  if (!case_) return;
  VisualState after = case_->visualState;
  after.camera = camera;
  pushEdit(after, description, editId, editSerial);
}

void MainWindow::addBookmark() {
  if (!case_) return;
  VisualState after = case_->visualState;
  const auto number = static_cast<int>(after.cameraBookmarks.size()) + 1;
  after.cameraBookmarks.push_back({tr("View %1").arg(number).toStdString(), renderView_->camera()});
  pushEdit(after, tr("Bookmark view"));
}

void MainWindow::goToBookmark(int index) {
  if (!case_ || index < 0 || index >= static_cast<int>(case_->visualState.cameraBookmarks.size()))
    return;
  const CameraBookmark& bookmark =
      case_->visualState.cameraBookmarks[static_cast<std::size_t>(index)];
  VisualState after = case_->visualState;
  after.camera = bookmark.camera;
  pushEdit(after, tr("Go to %1").arg(QString::fromStdString(bookmark.name)));
}

void MainWindow::setSegmentVisible(int segment, bool visible) {
  if (!case_ || segment < 0 || segment >= static_cast<int>(case_->visualState.segments.size()))
    return;
  VisualState after = case_->visualState;
  after.segments[static_cast<std::size_t>(segment)].visible = visible;
  const QString name =
      QString::fromStdString(case_->segments[static_cast<std::size_t>(segment)].name);
  pushEdit(after, visible ? tr("Show %1").arg(name) : tr("Hide %1").arg(name));
}

void MainWindow::selectSegment(int segment) {
  casePanel_->setSelectedSegment(segment);
  volumePanel_->setSelectedSegment(segment);
  for (SliceView* view : sliceViews_) view->setSelectedSegment(segment);
}

void MainWindow::onSegmentPicked(int segment, const glm::dvec3& point) {
  if (!case_) return;
  if (segment < 0) {
    statusBar()->showMessage(tr("No segment under the cursor"), 3000);
    return;
  }
  selectSegment(segment);
  setCrosshair(point);
  statusBar()->showMessage(
      tr("Picked %1")
          .arg(QString::fromStdString(case_->segments[static_cast<std::size_t>(segment)].name)));
}

void MainWindow::setCrosshair(const glm::dvec3& patient) {
  crosshair_ = patient;
  for (SliceView* view : sliceViews_) view->setCrosshair(patient);
  renderView_->setCrosshair(patient);
}

void MainWindow::applyVisualState(const VisualState& state) {
  if (!case_) return;
  const VisualState before = case_->visualState;
  case_->visualState = state;
  casePanel_->showState(state);
  volumePanel_->showState(state);
  renderPanel_->showState(state);
  if (slicesChanged(before, state)) {
    for (SliceView* view : sliceViews_) view->refresh();
  }
  if (before.camera != state.camera)
    renderView_->showCamera(state.camera);
  else
    renderView_->refresh();
}

// Before unsaved changes would be lost, asks whether to save them (`question` says what they are
// about to be lost to). True to go on: nothing was unsaved, it is saved, or discarded on purpose;
// false when the user cancels or the save fails.
bool MainWindow::settleUnsavedChanges(const QString& question) {
  if (!case_ || undoStack_->isClean()) return true;
  const auto answer = QMessageBox::question(
      this, tr("Unsaved changes"), question,
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Save) return save();
  return answer != QMessageBox::Cancel;
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!settleUnsavedChanges(tr("The case has changes that are not saved. Save them first?"))) {
    event->ignore();
    return;
  }
  autosave_->remove();  // nothing left to recover: saved, or discarded on purpose
  event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  const QList<QUrl> urls = event->mimeData()->urls();
  const bool local = !urls.isEmpty() && std::all_of(urls.begin(), urls.end(), [](const QUrl& url) {
    return url.isLocalFile();
  });
  if (local && task_ == nullptr) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  QStringList paths;
  for (const QUrl& url : event->mimeData()->urls()) paths.append(url.toLocalFile());
  event->acceptProposedAction();
  openPaths(paths);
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

// Saves to the case file it came from (or asks where); false when not saved.
bool MainWindow::save() {
  if (casePath_.isEmpty()) return saveCaseAs();
  if (saveCaseTo(casePath_)) return true;
  QMessageBox::warning(this, tr("Cannot save the case"), lastError_);
  return false;
}

bool MainWindow::saveCaseAs() {
  if (!case_) return false;
  const QString path = QFileDialog::getSaveFileName(this, tr("Save case"), casePath_,
                                                    tr("Diaphane case (*.diaphane.json)"));
  if (path.isEmpty()) return false;
  if (saveCaseTo(path)) return true;
  QMessageBox::warning(this, tr("Cannot save the case"), lastError_);
  return false;
}

bool MainWindow::saveCaseTo(const QString& path) {
  if (!case_) return false;
  try {
    CaseFile::write(*case_, path.toStdString());
  } catch (const LoadError& error) {
    lastError_ = DiagnosticText::describe(error.diagnostic());
    return false;
  }
  setCasePath(path);
  undoStack_->setClean();
  recentFiles_->add({path});
  statusBar()->showMessage(tr("Saved %1").arg(QFileInfo(path).fileName()));
  return true;
}

void MainWindow::chooseExport() {
  if (!case_) return;
  if (exportOptions_.view == ExportOptions::View::ThreeD) exportOptions_.size = renderView_->size();
  ExportDialog dialog(exportOptions_, this);
  if (dialog.exec() != QDialog::Accepted) return;
  exportOptions_ = dialog.options();
  const QString path =
      QFileDialog::getSaveFileName(this, tr("Export image"), QString(), tr("PNG image (*.png)"));
  if (path.isEmpty()) return;
  if (!exportImage(exportOptions_, path))
    QMessageBox::warning(this, tr("Cannot export the image"), lastError_);
}

QImage MainWindow::renderForExport(const ExportOptions& options) {
  if (options.view == ExportOptions::View::ThreeD) return renderView_->renderImage(options.size);
  // A slice view of its own at the chosen size, showing what the window's view shows.
  const auto index = static_cast<std::size_t>(options.view) - 1;
  SliceView view(kOrientations[index]);
  view.setAttribute(Qt::WA_DontShowOnScreen);
  view.resize(options.size);
  view.setCase(case_.get());
  view.setCrosshair(sliceViews_[index]->crosshair());
  view.setSelectedSegment(casePanel_->selectedSegment());
  QImage image(options.size, QImage::Format_RGB32);
  image.fill(Qt::black);
  view.render(&image);
  return image;
}

bool MainWindow::exportImage(const ExportOptions& options, const QString& path) {
  if (!case_) return false;
  const QImage image = annotateForExport(renderForExport(options), *case_, options);
  if (image.isNull()) {
    lastError_ = tr("The 3D view cannot render: %1").arg(renderView_->rendererError());
    return false;
  }
  if (!image.save(path, "PNG")) {
    lastError_ = tr("Cannot write %1").arg(path);
    return false;
  }
  statusBar()->showMessage(tr("Exported %1").arg(QFileInfo(path).fileName()));
  return true;
}

void MainWindow::openPaths(const QStringList& paths, bool quiet) {
  if (task_ != nullptr || paths.isEmpty()) return;
  if (!quiet &&
      !settleUnsavedChanges(tr("The open case has changes that are not saved. Save them first?"))) {
    return;
  }
  quiet_ = quiet;
  lastError_.clear();
  pendingPaths_ = paths;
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
  if (recovering_) {
    finishRecovery(std::move(loadedCase));
    emit loadFinished(true);
    return;
  }
  setCase(std::move(loadedCase));
  setCasePath(caseFileOf(pendingPaths_));
  recentFiles_->add(pendingPaths_);
  for (const Diagnostic& warning : warnings)
    std::fprintf(stderr, "%s\n", describe(warning).c_str());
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
  if (recovering_) {
    failRecovery(error);
  } else if (!quiet_ && error.code != DiagnosticCode::Cancelled) {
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
  undoStack_->clear();
  autosave_->caseOpened();
  for (SliceView* view : sliceViews_) view->setCase(case_.get());
  renderView_->setCase(case_.get());
  showCaseInPanels();
  if (case_) setCrosshair(sliceViews_[0]->crosshair());
  selectSegment(-1);
  updateTitle();
}

void MainWindow::showCaseInPanels() {
  casePanel_->setCase(case_.get());
  volumePanel_->setVolume(case_ && case_->volume ? case_->volume.get() : nullptr);
  volumePanel_->setSegments(case_.get());
  volumePanel_->setEnabled(case_ != nullptr);
  renderPanel_->setEnabled(case_ != nullptr);
  if (!case_) return;
  if (case_->volume) {
    const glm::dvec3 spacing = case_->volume->spacing();
    renderPanel_->setAutomaticStep(std::min({spacing.x, spacing.y, spacing.z}) / 2.0);
  }
  setSampling(renderPanel_->stepMm(), renderPanel_->preintegrated());
  volumePanel_->showState(case_->visualState);
  renderPanel_->showState(case_->visualState);
}

// The Render panel sets the step and the integrator only; the view keeps its other renderer
// settings.
void MainWindow::setSampling(double stepMm, bool preintegrated) {
  render::RendererSettings settings = renderView_->rendererSettings();
  settings.stepMm = stepMm;
  settings.preintegrated = preintegrated;
  renderView_->setRendererSettings(settings);
}

void MainWindow::showFrameStatistics(const render::FrameStatistics& statistics) {
  if (statistics.reusedPreviousFrame) return;  // the shown frame's report still holds
  const FrameStatusText status =
      renderView_->isConverged() ? FrameStatusText::describe(statistics)
                                 : FrameStatusText::refinement(0.0, renderView_->shownQuality());
  showFrameStatus(status);
}

void MainWindow::showRefinement(double progress, const FrameQuality& shown) {
  showFrameStatus(FrameStatusText::refinement(progress, shown));
}

void MainWindow::showFrameStatus(const FrameStatusText& status) {
  // A long report must not widen the window: it is elided, and complete in the tooltip.
  frameLabel_->setText(
      frameLabel_->fontMetrics().elidedText(status.text, Qt::ElideRight, kFrameLabelWidth));
  frameLabel_->setToolTip(status.text);
  frameLabel_->setStyleSheet(status.warning ? QStringLiteral("color: #d04040; font-weight: bold;")
                                            : QString());
  if (status.warning && task_ == nullptr) statusBar()->showMessage(status.text);
}

void MainWindow::setCasePath(const QString& path) {
  casePath_ = path;
  autosave_->setCaseFile(path);
}

bool MainWindow::offerRecovery(const QStringList& otherwise) {
  if (task_ != nullptr) return false;
  for (RecoverableAutosave& found : RecoverableAutosave::findAll(CaseAutosave::folder())) {
    if (!found.problem().isEmpty()) {
      const QString problem = found.problem();  // before setAside() moves the file
      RecoveryPrompt::reportUnrecoverable(this, problem, found.setAside());
      continue;
    }
    const RecoveryPrompt::Answer answer = RecoveryPrompt::ask(this, found);
    if (answer == RecoveryPrompt::Answer::Restore) {
      afterFailedRecovery_ = otherwise;
      restoreAutosave(std::move(found));
      return true;
    }
    if (answer == RecoveryPrompt::Answer::Discard) found.discard();
  }
  return false;
}

// Loads the autosave like any case file (its sources are the case's own data), then replays it
// on top of the state as last saved, so that it is unsaved work that undo can take back.
void MainWindow::restoreAutosave(RecoverableAutosave found) {
  recovering_ = std::make_unique<RecoverableAutosave>(std::move(found));
  const QString path = recovering_->path();
  openPaths({path});
  if (task_ == nullptr) {  // the user kept the open case: the autosave stays
    recovering_.reset();
    afterFailedRecovery_.clear();
  }
}

void MainWindow::finishRecovery(std::shared_ptr<Case> loadedCase) {
  const std::unique_ptr<RecoverableAutosave> found = std::move(recovering_);
  afterFailedRecovery_.clear();
  const VisualState recovered = loadedCase->visualState;
  const std::optional<VisualState> opened = found->openedState(loadedCase->segments.size());
  if (opened) loadedCase->visualState = *opened;
  setCase(std::move(loadedCase));
  setCasePath(found->caseFile());
  if (opened) {
    pushEdit(recovered, tr("Recovered changes"));
  } else {
    undoStack_->resetClean();  // no saved state to go back to, but the work is still unsaved
  }
  // This session keeps the work safe before the dead one's copy goes.
  autosave_->writeNow();
  found->discard();
  statusBar()->showMessage(tr("Recovered the unsaved changes"));
}

// The autosave cannot be opened (its data moved, or it is damaged): it is set aside, not lost.
// A cancelled load leaves it for the next start.
// Then the start opens what it would have opened without the autosave.
void MainWindow::failRecovery(const Diagnostic& error) {
  const std::unique_ptr<RecoverableAutosave> found = std::move(recovering_);
  const QStringList otherwise = std::exchange(afterFailedRecovery_, {});
  if (error.code != DiagnosticCode::Cancelled) {
    RecoveryPrompt::reportUnrecoverable(this, lastError_, found->setAside());
  }
  if (!otherwise.isEmpty()) openPaths(otherwise);
}

}  // namespace diaphane::ui
