#pragma once
// The workstation window. This version shows the loaded case: its metadata and segments in the
// case panel, the 3D hybrid view (frame statistics and any node-budget fallback in the status
// bar) and an axial slice view. Loading runs in a worker thread with progress and cancel;
// a failed load reports what failed and why, and leaves the open case untouched.
#include <QMainWindow>
#include <memory>

#include "FrameStatistics.h"
#include "model/Case.h"
#include "model/Diagnostic.h"

class QProgressDialog;
class QUndoStack;

namespace diaphane::ui {

class CasePanel;
class CaseLoadTask;
class SliceView;
class RenderView;
class ViewControlsPanel;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Starts loading in the background; `quiet` suppresses dialogs (for tests and scripts).
  void openPaths(const QStringList& paths, bool quiet = false);
  void setCase(std::shared_ptr<Case> loadedCase);
  [[nodiscard]] const Case* currentCase() const { return case_.get(); }
  [[nodiscard]] bool isLoading() const { return task_ != nullptr; }
  [[nodiscard]] QString lastError() const { return lastError_; }
  [[nodiscard]] QUndoStack* undoStack() const { return undoStack_; }

 signals:
  void loadFinished(bool succeeded);

 private:
  void createMenus();
  void chooseFiles();
  void chooseDicomFolder();
  void saveCaseAs();
  void onLoaded(std::shared_ptr<Case> loadedCase, std::vector<Diagnostic> warnings);
  void onFailed(const Diagnostic& error);
  void finishTask();
  void showFrameStatistics(const render::FrameStatistics& statistics);
  void createDocks();
  void pushEdit(const VisualState& after, const QString& description, int editId, int editSerial);
  void applyVisualState(const VisualState& state);
  void closeEvent(QCloseEvent* event) override;

  std::shared_ptr<Case> case_;
  CasePanel* casePanel_ = nullptr;
  SliceView* sliceView_ = nullptr;
  RenderView* renderView_ = nullptr;
  ViewControlsPanel* viewControls_ = nullptr;
  QUndoStack* undoStack_ = nullptr;
  CaseLoadTask* task_ = nullptr;
  QProgressDialog* progress_ = nullptr;
  bool quiet_ = false;
  QString lastError_;
};

}  // namespace diaphane::ui
