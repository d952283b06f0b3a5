#pragma once
// The workstation window.
// - Centre: the 3D hybrid view and the axial, coronal and sagittal slice views (ViewGrid
//   layouts), with one crosshair linked across all four.
// - Docks: Case (metadata, segments), Volume (window, transfer function, colour, ROI), Render
//   (mode, quality, shading, background, camera bookmarks) and History (the undo stack).
// - Every edit of the visual state goes through one QUndoStack (VisualStateCommand); its clean
//   state drives the title's modified mark and the prompt on close.
// - Loading runs in a worker thread with progress and cancel; a failed load reports what failed
//   and why, and leaves the open case untouched. Files open from the menus, recent files and
//   drag and drop.
// - Switching language at run time rebuilds the menus and docks in the new language.
// - Unsaved work is autosaved (CaseAutosave); at start, offerRecovery() offers the work of a
//   session that died, which comes back as unsaved changes on top of the case as last saved.
#include <QMainWindow>
#include <array>
#include <memory>

#include "model/Case.h"
#include "model/Diagnostic.h"
#include "model/FrameQuality.h"
#include "render/FrameStatistics.h"
#include "render/StereoMode.h"
#include "ui/ExportOptions.h"
#include "ui/FrameStatusText.h"

class QLabel;
class QMenu;
class QProgressDialog;
class QUndoStack;

namespace diaphane::ui {

class CaseAutosave;
class CasePanel;
class CaseLoadTask;
class RecentFiles;
class RecoverableAutosave;
class RenderPanel;
class RenderView;
class SliceView;
class ViewGrid;
class VolumePanel;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Starts loading in the background; `quiet` suppresses dialogs (for tests and scripts).
  void openPaths(const QStringList& paths, bool quiet = false);
  void setCase(std::shared_ptr<Case> loadedCase);
  // Writes the case to `path` (the case file stays the one to save to); false with a message in
  // lastError() when it cannot.
  bool saveCaseTo(const QString& path);
  // Renders a view with its captions and writes it as PNG; false with lastError() on failure.
  bool exportImage(const ExportOptions& options, const QString& path);
  void setLanguage(const QString& code);
  // Asks about each autosave left by a session that died: restore (loads it in the background and
  // returns true), or discard. False when nothing was restored. `otherwise` is what the start
  // would have opened: it is opened when the chosen restore fails or is cancelled, so that a
  // failed recovery does not leave an empty window.
  bool offerRecovery(const QStringList& otherwise = {});
  void setViewLayout(int layout);  // a ViewGrid::Layout

  [[nodiscard]] const Case* currentCase() const { return case_.get(); }
  [[nodiscard]] bool isLoading() const { return task_ != nullptr; }
  [[nodiscard]] QString lastError() const { return lastError_; }
  [[nodiscard]] QUndoStack* undoStack() const { return undoStack_; }
  [[nodiscard]] glm::dvec3 crosshair() const { return crosshair_; }
  // The case file a save goes to; empty until the case was loaded from or saved as one.
  [[nodiscard]] QString caseFilePath() const { return casePath_; }
  [[nodiscard]] CaseAutosave* autosave() const { return autosave_; }

 signals:
  void loadFinished(bool succeeded);

 protected:
  void changeEvent(QEvent* event) override;
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void createViews();
  void createDocks();
  void connectPanels();
  void createMenus();
  void createFileMenu();
  void createViewMenu();
  void createStereoMenu(QMenu* view);
  void showStereoInMenu(render::StereoMode mode);
  void createHeadsetAction(QMenu* view);
  void refreshHeadsetAction();
  void toggleHeadset(bool on);
  void onHeadsetEnded(const QString& error);
  void moveRoiFromHeadset(const RegionOfInterest& roi, bool newGrab);
  void createHelpMenu();
  void retranslate();
  void updateTitle();
  void showCaseInPanels();
  void chooseFiles();
  void chooseDicomFolder();
  bool settleUnsavedChanges(const QString& question);
  bool save();
  bool saveCaseAs();
  void chooseExport();
  void onLoaded(std::shared_ptr<Case> loadedCase, std::vector<Diagnostic> warnings);
  void onFailed(const Diagnostic& error);
  void finishTask();
  void setCasePath(const QString& path);
  void restoreAutosave(RecoverableAutosave found);
  void finishRecovery(std::shared_ptr<Case> loadedCase);
  void failRecovery(const Diagnostic& error);
  void showFrameStatistics(const render::FrameStatistics& statistics);
  void showRefinement(double progress, const FrameQuality& shown);
  void showFrameStatus(const FrameStatusText& status);
  void setSampling(double stepMm, bool preintegrated);
  void pushEdit(const VisualState& after, const QString& description, int editId, int editSerial);
  void pushEdit(const VisualState& after, const QString& description);  // one-off: never merges
  void pushCameraEdit(const Camera& camera, const QString& description, int editId, int editSerial);
  void addBookmark();
  void goToBookmark(int index);
  void setSegmentVisible(int segment, bool visible);
  void selectSegment(int segment);
  void onSegmentPicked(int segment, const glm::dvec3& point);
  void applyVisualState(const VisualState& state);
  void setCrosshair(const glm::dvec3& patient);
  [[nodiscard]] QImage renderForExport(const ExportOptions& options);

  std::shared_ptr<Case> case_;
  QString casePath_;  // the case file to save to; empty until loaded from or saved as one
  QStringList pendingPaths_;
  glm::dvec3 crosshair_{0.0};
  CasePanel* casePanel_ = nullptr;
  VolumePanel* volumePanel_ = nullptr;
  RenderPanel* renderPanel_ = nullptr;
  RenderView* renderView_ = nullptr;
  std::array<SliceView*, 3> sliceViews_{};
  ViewGrid* viewGrid_ = nullptr;
  QUndoStack* undoStack_ = nullptr;
  RecentFiles* recentFiles_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  std::vector<QAction*> layoutActions_;  // in ViewGrid::Layout order
  std::vector<QAction*> stereoActions_;  // Off, side by side, anaglyph
  QAction* headsetAction_ = nullptr;
  int headsetGrabSerial_ = 0;
  QLabel* frameLabel_ = nullptr;
  QLabel* readoutLabel_ = nullptr;
  CaseLoadTask* task_ = nullptr;
  CaseAutosave* autosave_ = nullptr;
  std::unique_ptr<RecoverableAutosave> recovering_;  // the autosave being loaded, if any
  QStringList afterFailedRecovery_;                  // offerRecovery's `otherwise`
  QProgressDialog* progress_ = nullptr;
  ExportOptions exportOptions_;
  bool quiet_ = false;
  QString lastError_;
};

}  // namespace diaphane::ui
