// GUI smoke tests of the workstation on the demo case, driving the real widgets with QTest
// events: each tool changes the VisualState and the 3D frame where it should, undo restores
// state and image, redo re-applies, a drag is one history entry; picking, camera edits and
// bookmarks, layouts, save / reopen, export, recent files, drag and drop, and switching
// language at run time.
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QListWidget>
#include <QMenuBar>
#include <QMimeData>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QUndoStack>
#include <QtTest>

#include "GlRenderHarness.h"
#include "RenderedFrame.h"
#include "TestData.h"
#include "io/CaseFile.h"
#include "model/Diagnostics.h"
#include "model/ProgressiveQuality.h"
#include "ui/CrosshairOverlay.h"
#include "ui/ExportOptions.h"
#include "ui/MainWindow.h"
#include "ui/RecentFiles.h"
#include "ui/RenderView.h"
#include "ui/SliceView.h"

using diaphane::ui::MainWindow;
using diaphane::ui::RenderView;

namespace {

QString demoCase() {
  return QString::fromStdString(diaphane::test::repoPath("data/demo/demo.diaphane.json"));
}

bool load(MainWindow& window, const QStringList& paths) {
  QSignalSpy finished(&window, &MainWindow::loadFinished);
  window.openPaths(paths, true);
  return finished.wait(120000) && finished.first().first().toBool();
}

using diaphane::test::renderedFrame;

int segmentNamed(const diaphane::Case& shown, const std::string& name) {
  for (std::size_t i = 0; i < shown.segments.size(); ++i) {
    if (shown.segments[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

// The screen box of a segment's mesh bounds in the 3D view, grown by a pixel for rasterisation.
QRect screenBox(RenderView* view, const diaphane::Mesh& mesh) {
  const diaphane::Bounds bounds = mesh.bounds();
  double left = 1e9, top = 1e9, right = -1e9, bottom = -1e9;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 point((corner & 1) ? bounds.max.x : bounds.min.x,
                           (corner & 2) ? bounds.max.y : bounds.min.y,
                           (corner & 4) ? bounds.max.z : bounds.min.z);
    const auto at = view->toWidget(point);
    if (!at) return {};
    left = std::min(left, at->x());
    right = std::max(right, at->x());
    top = std::min(top, at->y());
    bottom = std::max(bottom, at->y());
  }
  return QRectF(QPointF(left, top), QPointF(right, bottom)).toAlignedRect().adjusted(-2, -2, 2, 2);
}

struct Difference {
  int inside = 0;
  int outside = 0;
};

Difference differenceAround(const QImage& a, const QImage& b, const QRect& region) {
  Difference difference;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      if (a.pixel(x, y) == b.pixel(x, y)) continue;
      (region.contains(x, y) ? difference.inside : difference.outside) += 1;
    }
  }
  return difference;
}

QTreeWidgetItem* itemNamed(QTreeWidget* list, const QString& name) {
  for (int i = 0; i < list->topLevelItemCount(); ++i) {
    if (list->topLevelItem(i)->text(0) == name) return list->topLevelItem(i);
  }
  return nullptr;
}

}  // namespace

class WorkstationGLTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    // Recent files and the language go to a settings file of this run, not the user's.
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsFolder_.path());
    QCoreApplication::setOrganizationName(QStringLiteral("DiaphaneTest"));
  }

  void init() {
    window_ = std::make_unique<MainWindow>();
    window_->resize(1400, 900);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QVERIFY(load(*window_, {demoCase()}));
    view_ = window_->findChild<RenderView*>(QStringLiteral("renderView"));
    QVERIFY(view_ != nullptr);
  }

  void cleanup() {
    if (window_) window_->undoStack()->setClean();  // no prompt on close
    window_.reset();
  }

  void hidingASegmentChangesOnlyItsPixelsAndUndoRestoresThem() {
    const diaphane::Case& shown = *window_->currentCase();
    const int liver = segmentNamed(shown, "Liver");
    QVERIFY(liver >= 0);
    auto* list = window_->findChild<QTreeWidget*>(QStringLiteral("segmentList"));
    QTreeWidgetItem* item = itemNamed(list, QStringLiteral("Liver"));
    QVERIFY(item != nullptr);
    const QImage before = renderedFrame(view_);
    const QRect region = screenBox(view_, *shown.segments[static_cast<std::size_t>(liver)].mesh);
    QVERIFY(!region.isEmpty());

    // The visibility check of the list, clicked as a user would.
    list->scrollToItem(item);
    const QRect checkArea = list->visualItemRect(item);
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {},
                      QPoint(checkArea.left() + 10, checkArea.center().y()));
    QCOMPARE(window_->currentCase()->visualState.segments[static_cast<std::size_t>(liver)].visible,
             false);
    const QImage hidden = renderedFrame(view_);
    const Difference change = differenceAround(before, hidden, region);
    QVERIFY2(change.inside > 500,
             qPrintable(QStringLiteral("%1 pixels changed").arg(change.inside)));
    QCOMPARE(change.outside, 0);

    window_->undoStack()->undo();
    QVERIFY(window_->currentCase()->visualState.segments[static_cast<std::size_t>(liver)].visible);
    QCOMPARE(item->checkState(0), Qt::Checked);
    QCOMPARE(renderedFrame(view_), before);
    window_->undoStack()->redo();
    QCOMPARE(renderedFrame(view_), hidden);
  }

  void anOpacityDragIsOneEntry() {
    const int liver = segmentNamed(*window_->currentCase(), "Liver");
    auto* slider = window_->findChild<QSlider*>(QStringLiteral("segmentOpacity%1").arg(liver));
    QVERIFY(slider != nullptr);
    const QImage before = renderedFrame(view_);
    const int entries = window_->undoStack()->count();
    slider->setSliderDown(true);
    for (const int value : {80, 60, 40, 20}) slider->setValue(value);
    slider->setSliderDown(false);
    QCOMPARE(window_->undoStack()->count(), entries + 1);
    QCOMPARE(window_->currentCase()->visualState.segments[static_cast<std::size_t>(liver)].opacity,
             0.2F);
    QVERIFY(renderedFrame(view_) != before);
    window_->undoStack()->undo();
    QCOMPARE(renderedFrame(view_), before);
  }

  void clickingPicksTheSegmentUnderTheCursor() {
    const diaphane::Case& shown = *window_->currentCase();
    const int liver = segmentNamed(shown, "Liver");
    renderedFrame(view_);
    const QRect region = screenBox(view_, *shown.segments[static_cast<std::size_t>(liver)].mesh);
    // A point of the liver's screen box where the liver is the nearest surface.
    std::optional<QPoint> onLiver;
    for (int y = region.top(); y < region.bottom() && !onLiver; y += 6) {
      for (int x = region.left(); x < region.right() && !onLiver; x += 6) {
        if (view_->segmentAt(QPointF(x, y)) == liver) onLiver = QPoint(x, y);
      }
    }
    QVERIFY(onLiver.has_value());
    QTest::mouseClick(view_, Qt::LeftButton, {}, *onLiver);
    auto* list = window_->findChild<QTreeWidget*>(QStringLiteral("segmentList"));
    QVERIFY(list->currentItem() != nullptr);
    QCOMPARE(list->currentItem()->text(0), QStringLiteral("Liver"));
    // The crosshair moved onto the picked surface, inside the liver's bounds.
    const diaphane::Bounds bounds = shown.segments[static_cast<std::size_t>(liver)].mesh->bounds();
    const glm::dvec3 crosshair = window_->crosshair();
    for (int axis = 0; axis < 3; ++axis) {
      QVERIFY(crosshair[axis] >= bounds.min[axis] - 1.0 &&
              crosshair[axis] <= bounds.max[axis] + 1.0);
    }
    // A click on the background picks nothing and selects nothing new.
    QTest::mouseClick(view_, Qt::LeftButton, {}, QPoint(3, 3));
    QCOMPARE(list->currentItem()->text(0), QStringLiteral("Liver"));
  }

  void cameraDragsAreUndoableAndBookmarksComeBack() {
    QUndoStack* history = window_->undoStack();
    const QImage front = renderedFrame(view_);
    const diaphane::Camera start = view_->camera();
    QTest::mousePress(view_, Qt::LeftButton, {}, QPoint(300, 300));
    QTest::mouseMove(view_, QPoint(340, 300));
    QTest::mouseMove(view_, QPoint(400, 320));
    QTest::mouseRelease(view_, Qt::LeftButton, {}, QPoint(400, 320));
    QCOMPARE(history->count(), 1);
    QCOMPARE(history->text(0), QStringLiteral("Rotate view"));
    const diaphane::Camera turned = view_->camera();
    QVERIFY(!(turned == start));
    QVERIFY(window_->currentCase()->visualState.camera == turned);

    // Bookmark the turned view, pan away, go back to the bookmark.
    window_->findChild<QPushButton*>(QStringLiteral("addBookmark"))->click();
    QCOMPARE(window_->currentCase()->visualState.cameraBookmarks.size(), std::size_t{1});
    QTest::mousePress(view_, Qt::RightButton, {}, QPoint(300, 300));
    QTest::mouseMove(view_, QPoint(360, 330));
    QTest::mouseRelease(view_, Qt::RightButton, {}, QPoint(360, 330));
    QVERIFY(!(view_->camera() == turned));
    QCOMPARE(view_->camera().focalPoint == turned.focalPoint, false);
    auto* bookmarks = window_->findChild<QListWidget*>(QStringLiteral("cameraBookmarks"));
    bookmarks->setCurrentRow(0);
    window_->findChild<QPushButton*>(QStringLiteral("goToBookmark"))->click();
    QVERIFY(view_->camera() == turned);

    // Undo everything: the first frame comes back exactly.
    while (history->canUndo()) history->undo();
    QVERIFY(view_->camera() == start);
    QVERIFY(window_->currentCase()->visualState.cameraBookmarks.empty());
    QCOMPARE(renderedFrame(view_), front);
  }

  // While the user drags, the frames keep to the frame budget (here a budget nothing meets, so
  // the cheapest quality: a fraction of the size, a longer step), each rendered in slices
  // between turns of the event loop; when the drag ends, the view refines to a frame identical,
  // byte for byte, to a full-quality render of the same state and camera by an independent
  // renderer in its own context.
  void anInteractionEndsInTheFullQualityFrame() {
    (void)renderedFrame(view_);
    const glm::ivec2 full = view_->lastFrameSize();
    view_->setFrameBudget(1.0);
    QSignalSpy shown(view_, &RenderView::frameShown);
    QSignalSpy refining(view_, &RenderView::refining);
    QTest::mousePress(view_, Qt::LeftButton, {}, QPoint(300, 300));
    QTest::mouseMove(view_, QPoint(330, 310));
    QVERIFY(shown.wait(60000));
    QVERIFY(view_->isInteracting());
    const diaphane::FrameQuality cheapest = diaphane::ProgressiveQuality::ladder().back();
    QVERIFY(view_->shownQuality() == cheapest);
    QVERIFY(view_->lastFrameSize().x < full.x && view_->lastFrameSize().y < full.y);
    // The loaded case has its mesh levels, and the cheap frame draws coarser ones.
    QVERIFY(view_->statistics().segmentsCoarser > 0);
    QTest::mouseMove(view_, QPoint(380, 330));
    QTest::mouseRelease(view_, Qt::LeftButton, {}, QPoint(380, 330));
    const QImage converged = renderedFrame(view_);
    view_->setFrameBudget(diaphane::ProgressiveQuality::kDefaultBudgetMs);
    QVERIFY2(refining.count() > 2, "the refinement was not spread over several slices");
    QVERIFY(view_->shownQuality().full());
    QCOMPARE(view_->statistics().segmentsCoarser, std::size_t{0});
    QCOMPARE(view_->lastFrameSize(), full);
    QCOMPARE(converged.size(), QSize(full.x, full.y));

    diaphane::test::GlRenderHarness independent;
    QVERIFY2(independent.isValid(), independent.error().c_str());
    independent.setCase(*window_->currentCase());
    const diaphane::test::GlFrame expected = independent.render(
        window_->currentCase()->visualState, view_->camera(), full, view_->rendererSettings());
    int differing = 0;
    for (int y = 0; y < full.y; ++y) {
      for (int x = 0; x < full.x; ++x) {
        const std::size_t i = 4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(full.x) +
                                   static_cast<std::size_t>(x));
        const QRgb pixel = converged.pixel(x, y);
        if (qRed(pixel) != expected.rgba[i] || qGreen(pixel) != expected.rgba[i + 1] ||
            qBlue(pixel) != expected.rgba[i + 2]) {
          ++differing;
        }
      }
    }
    QCOMPARE(differing, 0);
  }

  void renderToolsChangeTheFrame() {
    auto* mode = window_->findChild<QComboBox*>(QStringLiteral("renderMode"));
    mode->setCurrentIndex(2);  // the volume alone shows the step and the shading best
    const QImage volume = renderedFrame(view_);
    // Quality is a preference of the workstation, not an edit of the case.
    auto* quality = window_->findChild<QComboBox*>(QStringLiteral("renderQuality"));
    const int entries = window_->undoStack()->count();
    quality->setCurrentIndex(0);
    QCOMPARE(window_->undoStack()->count(), entries);
    const QImage fast = renderedFrame(view_);
    QVERIFY(fast != volume);
    quality->setCurrentIndex(1);
    QCOMPARE(renderedFrame(view_), volume);
    // So is the integrator; it keeps the step, and the view's other settings.
    auto* preintegrated = window_->findChild<QCheckBox*>(QStringLiteral("preintegrated"));
    const double detail = view_->rendererSettings().meshDetailPixels;
    preintegrated->click();
    QCOMPARE(window_->undoStack()->count(), entries);
    QVERIFY(view_->rendererSettings().preintegrated);
    QCOMPARE(view_->rendererSettings().stepMm, 0.0);
    QCOMPARE(view_->rendererSettings().meshDetailPixels, detail);
    QVERIFY(renderedFrame(view_) != volume);
    preintegrated->click();
    QVERIFY(!view_->rendererSettings().preintegrated);
    QCOMPARE(renderedFrame(view_), volume);
    // Shading and background are undoable edits.
    auto* shading = window_->findChild<QCheckBox*>(QStringLiteral("gradientShading"));
    shading->click();
    QVERIFY(window_->currentCase()->visualState.gradientShading);
    QVERIFY(renderedFrame(view_) != volume);
    auto* background = window_->findChild<QComboBox*>(QStringLiteral("background"));
    background->setCurrentIndex(3);
    emit background->activated(3);
    QCOMPARE(window_->currentCase()->visualState.background, glm::vec3(1.0F));
    const QImage white = renderedFrame(view_);
    QCOMPARE(QColor(white.pixel(2, 2)), QColor(Qt::white));
    window_->undoStack()->undo();
    window_->undoStack()->undo();
    QCOMPARE(renderedFrame(view_), volume);
  }

  void volumeToolsChangeTheFrame() {
    window_->findChild<QComboBox*>(QStringLiteral("renderMode"))->setCurrentIndex(1);  // hybrid
    QUndoStack* history = window_->undoStack();
    const QImage start = renderedFrame(view_);
    // Transfer function preset.
    auto* presets = window_->findChild<QComboBox*>(QStringLiteral("transferFunctionPresets"));
    QVERIFY(presets != nullptr && presets->count() >= 5);
    presets->setCurrentIndex(presets->findText(QStringLiteral("CT bone")));
    QVERIFY(window_->currentCase()->visualState.transferFunction ==
            diaphane::TransferFunction::ctBone());
    const QImage bone = renderedFrame(view_);
    QVERIFY(bone != start);
    // A hue drag: one entry, a new image.
    auto* hue = window_->findChild<QSlider*>(QStringLiteral("hue"));
    const int entries = history->count();
    hue->setSliderDown(true);
    for (const int value : {30, 60, 90}) hue->setValue(value);
    hue->setSliderDown(false);
    QCOMPARE(history->count(), entries + 1);
    QCOMPARE(window_->currentCase()->visualState.colorAdjustment.hueDegrees, 90.0);
    const QImage hued = renderedFrame(view_);
    QVERIFY(hued != bone);
    // The ROI fitted to the liver, clipping the meshes: the image changes outside the liver.
    const int liver = segmentNamed(*window_->currentCase(), "Liver");
    auto* segment = window_->findChild<QComboBox*>(QStringLiteral("roiSegment"));
    segment->setCurrentIndex(segment->findText(QStringLiteral("Liver")));
    window_->findChild<QPushButton*>(QStringLiteral("roiFitToSegment"))->click();
    const diaphane::RegionOfInterest& roi = window_->currentCase()->visualState.roi;
    QVERIFY(roi.enabled);
    const diaphane::Bounds bounds =
        window_->currentCase()->segments[static_cast<std::size_t>(liver)].mesh->bounds();
    QVERIFY(std::abs(roi.center.x - (bounds.min.x + bounds.max.x) / 2.0) < 1e-6);
    QVERIFY(renderedFrame(view_) != hued);
    // Undo all three: the first image again.
    while (history->count() > 0 && history->canUndo()) history->undo();
    QCOMPARE(renderedFrame(view_), start);
  }

  void theCrosshairIsLinkedAcrossTheViews() {
    window_->setViewLayout(1);
    QTest::qWait(50);
    auto* axial = window_->findChild<diaphane::ui::SliceView*>(QStringLiteral("sliceViewAxial"));
    auto* coronal =
        window_->findChild<diaphane::ui::SliceView*>(QStringLiteral("sliceViewCoronal"));
    auto* sagittal =
        window_->findChild<diaphane::ui::SliceView*>(QStringLiteral("sliceViewSagittal"));
    const glm::dvec3 before = window_->crosshair();
    renderedFrame(view_);
    QSignalSpy frames(view_, &RenderView::frameRendered);
    // A click in the axial view moves the coronal and sagittal slices to that point.
    const QPointF target = axial->toWidget(before) + QPointF(25.0, -15.0);
    QTest::mouseClick(axial, Qt::LeftButton, {}, target.toPoint());
    // The 3D frame did not change, so it is not rendered again (only its overlay moves).
    QTest::qWait(300);
    QCOMPARE(frames.count(), 0);
    const glm::dvec3 clicked = window_->crosshair();
    QVERIFY(glm::length(clicked - before) > 5.0);
    QVERIFY(std::abs(axial->plane().signedDistance(clicked)) < 1e-6);  // on the axial plane shown
    QVERIFY(std::abs(clicked.z - before.z) <= 0.5 * axial->sliceStep() + 1e-6);
    QVERIFY(glm::length(coronal->crosshair() - clicked) < 1e-6);
    QVERIFY(glm::length(sagittal->crosshair() - clicked) < 1e-6);
    // The wheel in the coronal view moves the axial view's crosshair along y.
    QWheelEvent wheel(QPointF(50, 50), coronal->mapToGlobal(QPointF(50, 50)), QPoint(),
                      QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(coronal, &wheel);
    QVERIFY(std::abs(window_->crosshair().y - clicked.y) > 1.0);
    QVERIFY(glm::length(axial->crosshair() - window_->crosshair()) < 1e-6);
    // The 3D view draws the crosshair where the point projects.
    const auto projected = view_->toWidget(window_->crosshair());
    QVERIFY(projected.has_value());
    auto* overlay = view_->findChild<diaphane::ui::CrosshairOverlay*>();
    QVERIFY(overlay != nullptr && !overlay->arms().empty());
    QVERIFY(std::abs(overlay->arms().front().first.center().x() - projected->x()) < 1e-6);
  }

  void layoutsShowTheSliceViews() {
    const QString names[] = {QStringLiteral("sliceViewAxial"), QStringLiteral("sliceViewCoronal"),
                             QStringLiteral("sliceViewSagittal")};
    window_->setViewLayout(0);
    QTest::qWait(50);
    for (const QString& name : names) QVERIFY(!window_->findChild<QWidget*>(name)->isVisible());
    window_->setViewLayout(1);
    QTest::qWait(50);
    for (const QString& name : names) {
      auto* slice = window_->findChild<QWidget*>(name);
      QVERIFY(slice->isVisible());
      // 2x2: every view gets about a quarter of the centre.
      QVERIFY(std::abs(slice->width() - view_->width()) < 20);
    }
    window_->setViewLayout(2);
    QTest::qWait(50);
    QVERIFY(view_->width() > 2 * window_->findChild<QWidget*>(names[0])->width());
  }

  void savedStateReopensIdentically() {
    // Edits of several kinds, then save, close, reopen.
    auto* mode = window_->findChild<QComboBox*>(QStringLiteral("renderMode"));
    mode->setCurrentIndex(2);
    QTest::mousePress(view_, Qt::LeftButton, {}, QPoint(300, 300));
    QTest::mouseMove(view_, QPoint(380, 260));
    QTest::mouseRelease(view_, Qt::LeftButton, {}, QPoint(380, 260));
    window_->findChild<QPushButton*>(QStringLiteral("addBookmark"))->click();
    const int liver = segmentNamed(*window_->currentCase(), "Liver");
    auto* slider = window_->findChild<QSlider*>(QStringLiteral("segmentOpacity%1").arg(liver));
    slider->setValue(35);
    const diaphane::VisualState edited = window_->currentCase()->visualState;
    QTemporaryDir folder;
    const QString path = folder.filePath(QStringLiteral("saved.diaphane.json"));
    QVERIFY2(window_->saveCaseTo(path), qPrintable(window_->lastError()));
    QVERIFY(window_->undoStack()->isClean());
    QVERIFY(!window_->isWindowModified());
    window_.reset();

    MainWindow reopened;
    reopened.resize(1400, 900);
    reopened.show();
    QVERIFY(load(reopened, {path}));
    QVERIFY(reopened.currentCase()->visualState == edited);
    auto* view = reopened.findChild<RenderView*>(QStringLiteral("renderView"));
    QVERIFY(view->camera() == *edited.camera);
    QCOMPARE(reopened.findChild<QComboBox*>(QStringLiteral("renderMode"))->currentIndex(), 2);
    // Recent files lists the saved case first.
    diaphane::ui::RecentFiles recent;
    QVERIFY(!recent.entries().isEmpty());
    QCOMPARE(recent.entries().first(), QStringList{QFileInfo(path).absoluteFilePath()});
  }

  void aBadFileLeavesTheCaseIntact() {
    const diaphane::Case* before = window_->currentCase();
    const diaphane::VisualState state = before->visualState;
    QTemporaryDir dir;
    const QString broken = dir.filePath(QStringLiteral("broken.diaphane.json"));
    QFile file(broken);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("{\"format\": \"diaphane-case\", \"version\": 1, \"visualState\": {\"roi\": [1]}}");
    file.close();
    QVERIFY(!load(*window_, {broken}));
    QCOMPARE(window_->currentCase(), before);
    QVERIFY(window_->currentCase()->visualState == state);
    QVERIFY2(window_->lastError().contains(QStringLiteral("broken.diaphane.json")),
             qPrintable(window_->lastError()));
  }

  void exportsAMarkedImageAtTheChosenSize() {
    QTemporaryDir folder;
    diaphane::ui::ExportOptions options;
    options.size = QSize(480, 270);
    const QString marked = folder.filePath(QStringLiteral("marked.png"));
    QVERIFY2(window_->exportImage(options, marked), qPrintable(window_->lastError()));
    options.notForDiagnosticUseMark = false;
    const QString plain = folder.filePath(QStringLiteral("plain.png"));
    QVERIFY(window_->exportImage(options, plain));
    const QImage a(marked);
    const QImage b(plain);
    QCOMPARE(a.size(), QSize(480, 270));
    // The mark sits in the bottom-right corner and nowhere else.
    const Difference mark = differenceAround(a, b, QRect(240, 200, 240, 70));
    QVERIFY(mark.inside > 50);
    QCOMPARE(mark.outside, 0);
    // A slice view exports too, at its own chosen size.
    options.view = diaphane::ui::ExportOptions::View::Coronal;
    options.size = QSize(300, 400);
    const QString coronal = folder.filePath(QStringLiteral("coronal.png"));
    QVERIFY(window_->exportImage(options, coronal));
    QCOMPARE(QImage(coronal).size(), QSize(300, 400));
  }

  void droppedFilesOpen() {
    QTemporaryDir folder;
    const QString copy = folder.filePath(QStringLiteral("dropped.diaphane.json"));
    QVERIFY(window_->saveCaseTo(copy));
    QMimeData data;
    data.setUrls({QUrl::fromLocalFile(copy)});
    QDragEnterEvent enter(QPoint(50, 50), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(window_.get(), &enter);
    QVERIFY(enter.isAccepted());
    QSignalSpy finished(window_.get(), &MainWindow::loadFinished);
    const diaphane::Case* before = window_->currentCase();
    QDropEvent drop(QPointF(50, 50), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(window_.get(), &drop);
    QVERIFY(finished.wait(120000));
    QVERIFY(finished.first().first().toBool());
    QVERIFY(window_->currentCase() != before);
  }

  void switchesLanguageAtRunTime() {
    QCOMPARE(window_->menuBar()->actions().first()->text(), QStringLiteral("&File"));
    window_->setLanguage(QStringLiteral("de"));
    QTRY_COMPARE(window_->menuBar()->actions().first()->text(), QStringLiteral("&Datei"));
    auto* caseDock = window_->findChild<QDockWidget*>(QStringLiteral("caseDock"));
    QVERIFY(caseDock != nullptr);
    QCOMPARE(caseDock->windowTitle(), QStringLiteral("Fall"));
    // The rebuilt panels still drive the case.
    auto* mode = window_->findChild<QComboBox*>(QStringLiteral("renderMode"));
    mode->setCurrentIndex(0);
    QCOMPARE(window_->currentCase()->visualState.renderMode, diaphane::RenderMode::MeshesOnly);
    window_->setLanguage(QStringLiteral("en"));
    QTRY_COMPARE(window_->menuBar()->actions().first()->text(), QStringLiteral("&File"));
    window_->setLanguage(QString());
  }

 private:
  QTemporaryDir settingsFolder_;
  std::unique_ptr<MainWindow> window_;
  RenderView* view_ = nullptr;
};

QTEST_MAIN(WorkstationGLTest)
#include "WorkstationGLTest.moc"
