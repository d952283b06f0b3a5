// The window opens the bundled demo case in the background and shows it; the Render panel's step
// leaves the 3D view's other renderer settings as they are; unsaved changes are asked about before
// closing or opening another case; a failed load reports the file and the reason and leaves the
// open case untouched.
#include <QAbstractButton>
#include <QApplication>
#include <QComboBox>
#include <QFileInfo>
#include <QLineEdit>
#include <QMessageBox>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTimer>
#include <QTreeWidget>
#include <QUndoStack>
#include <QtTest>
#include <fstream>

#include "RenderedFrame.h"
#include "TestData.h"
#include "ui/FrameStatusText.h"
#include "ui/MainWindow.h"
#include "ui/RenderView.h"
#include "ui/SliceView.h"

using diaphane::ui::MainWindow;

namespace {

QString demoCase() {
  return QString::fromStdString(diaphane::test::repoPath("data/demo/demo.diaphane.json"));
}

bool loadQuietly(MainWindow& window, const QStringList& paths) {
  QSignalSpy finished(&window, &MainWindow::loadFinished);
  window.openPaths(paths, true);
  if (!finished.wait(120000)) return false;
  return finished.first().first().toBool();
}

// Answers the next message box with `button` once it shows, and keeps its text in `text`.
void answerNextQuestion(QMessageBox::StandardButton button, QString* text) {
  auto* poll = new QTimer;
  QObject::connect(poll, &QTimer::timeout, poll, [poll, button, text] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (box == nullptr) return;
    poll->stop();  // deleted later: it must not answer the next box too
    poll->deleteLater();
    *text = box->text();
    box->button(button)->click();
  });
  poll->start(10);
}

}  // namespace

class MainWindowGLTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void opensTheDemoCase() {
    MainWindow window;
    window.show();
    QVERIFY(loadQuietly(window, {demoCase()}));
    const diaphane::Case* shown = window.currentCase();
    QVERIFY(shown != nullptr && shown->volume != nullptr);
    QVERIFY(shown->segments.size() >= 20);
    auto* list = window.findChild<QTreeWidget*>(QStringLiteral("segmentList"));
    QVERIFY(list != nullptr);
    QCOMPARE(list->topLevelItemCount(), static_cast<int>(shown->segments.size()));
    // The filter box narrows the list to matching names.
    auto* filter = window.findChild<QLineEdit*>(QStringLiteral("segmentFilter"));
    QVERIFY(filter != nullptr);
    filter->setText(QStringLiteral("liver"));
    int visible = 0;
    for (int i = 0; i < list->topLevelItemCount(); ++i)
      visible += list->topLevelItem(i)->isHidden() ? 0 : 1;
    QCOMPARE(visible, 1);
    auto* slices = window.findChild<diaphane::ui::SliceView*>(QStringLiteral("sliceViewAxial"));
    QVERIFY(slices != nullptr);
    QCOMPARE(slices->sliceCount(), shown->volume->dimensions().z);
  }

  // A folder holding one case file opens that case, and saving goes back to that file rather
  // than asking where to save.
  void aCaseFolderSavesToItsCaseFile() {
    MainWindow window;
    window.show();
    const QString folder = QString::fromStdString(diaphane::test::repoPath("data/demo"));
    QVERIFY(loadQuietly(window, {folder}));
    QCOMPARE(QFileInfo(window.caseFilePath()).canonicalFilePath(),
             QFileInfo(demoCase()).canonicalFilePath());
  }

  void theThreeDViewRendersTheCase() {
    MainWindow window;
    window.resize(1000, 700);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(loadQuietly(window, {demoCase()}));
    auto* view = window.findChild<diaphane::ui::RenderView*>(QStringLiteral("renderView"));
    QVERIFY(view != nullptr);
    QVERIFY(diaphane::test::waitForConvergedFrame(view));
    QVERIFY2(view->rendererError().isEmpty(), qPrintable(view->rendererError()));
    QCOMPARE(view->statistics().glErrors, 0U);
    QVERIFY(view->statistics().fragments > 0);
    const QImage frame = view->grabFramebuffer();
    int lit = 0;
    for (int y = 0; y < frame.height(); y += 4) {
      for (int x = 0; x < frame.width(); x += 4) lit += qGray(frame.pixel(x, y)) > 30 ? 1 : 0;
    }
    QVERIFY2(lit > 100, qPrintable(QString("only %1 lit samples in the 3D view").arg(lit)));
    // Orbiting changes the camera and the image.
    const auto before = view->camera();
    QTest::mousePress(view, Qt::LeftButton, {}, QPoint(100, 100));
    QTest::mouseMove(view, QPoint(160, 110));
    QTest::mouseRelease(view, Qt::LeftButton, {}, QPoint(160, 110));
    QVERIFY(!(view->camera() == before));
  }

  // The status bar says what the frame cost, and when no list was needed, that it was not built.
  void theStatusTextDescribesTheFrame() {
    diaphane::render::FrameStatistics listed;
    listed.totalGpuMs = 250.0;
    listed.listPassMs = 90.0;
    listed.fragments = 85691;
    listed.maxListLength = 14;
    const auto withLists = diaphane::ui::FrameStatusText::describe(listed);
    QVERIFY2(withLists.text.contains(QStringLiteral("85691 fragments")),
             qPrintable(withLists.text));
    QVERIFY(!withLists.warning);
    diaphane::render::FrameStatistics opaque;
    opaque.opaqueSurfacesOnly = true;
    opaque.totalGpuMs = 147.0;
    opaque.depthPassMs = 45.0;
    opaque.resolvePassMs = 102.0;
    const auto surfaces = diaphane::ui::FrameStatusText::describe(opaque);
    QVERIFY2(surfaces.text.contains(QStringLiteral("surfaces 45")) &&
                 surfaces.text.contains(QStringLiteral("no fragment lists")),
             qPrintable(surfaces.text));
    QVERIFY(!surfaces.text.contains(QStringLiteral("fragments,")));
  }

  // The step is the only renderer setting the window sets, when a case is shown and when the
  // quality changes: the view's other settings stay.
  void theStepLeavesTheOtherRendererSettings() {
    MainWindow window;
    window.show();
    auto* view = window.findChild<diaphane::ui::RenderView*>(QStringLiteral("renderView"));
    auto* quality = window.findChild<QComboBox*>(QStringLiteral("renderQuality"));
    QVERIFY(view != nullptr && quality != nullptr);
    diaphane::render::RendererSettings own = view->rendererSettings();
    own.jitter = false;
    own.jitterSeed = 7;
    own.nodeBudgetBytes = 64ULL << 20;
    view->setRendererSettings(own);
    const auto keepsOwn = [view] {
      const diaphane::render::RendererSettings& now = view->rendererSettings();
      return !now.jitter && now.jitterSeed == 7U && now.nodeBudgetBytes == (64ULL << 20);
    };
    QVERIFY(loadQuietly(window, {demoCase()}));
    QVERIFY(keepsOwn());
    const int before = quality->currentIndex();
    quality->setCurrentIndex(before == 0 ? 2 : 0);  // Fast or Fine: a step of their own
    QVERIFY(view->rendererSettings().stepMm > 0.0);
    QVERIFY(keepsOwn());
    quality->setCurrentIndex(before);  // the choice is remembered in the settings
  }

  // Cancel keeps the window and the case with its changes; discard lets the window close.
  void unsavedChangesAreAskedAbout() {
    MainWindow window;
    window.show();
    QVERIFY(loadQuietly(window, {demoCase()}));
    auto* view = window.findChild<diaphane::ui::RenderView*>(QStringLiteral("renderView"));
    QVERIFY(view != nullptr);
    view->goToStandardView(QStringLiteral("left"), QStringLiteral("Left"));
    QVERIFY(!window.undoStack()->isClean());
    QString asked;
    answerNextQuestion(QMessageBox::Cancel, &asked);
    window.openPaths({demoCase()});
    QVERIFY2(asked.startsWith(QStringLiteral("The open case has changes")), qPrintable(asked));
    QVERIFY(!window.isLoading());
    answerNextQuestion(QMessageBox::Cancel, &asked);
    QVERIFY(!window.close());
    QVERIFY2(asked.startsWith(QStringLiteral("The case has changes")), qPrintable(asked));
    QVERIFY(window.isVisible());
    QVERIFY(!window.undoStack()->isClean());
    asked.clear();
    answerNextQuestion(QMessageBox::Discard, &asked);
    QVERIFY(window.close());
    QVERIFY(!asked.isEmpty());
  }

  void failedLoadKeepsTheOpenCase() {
    MainWindow window;
    QVERIFY(loadQuietly(window, {demoCase()}));
    const diaphane::Case* before = window.currentCase();
    QTemporaryDir dir;
    const QString broken = dir.filePath(QStringLiteral("broken.nii"));
    std::ofstream(broken.toStdString(), std::ios::binary) << "this is not a NIfTI file";
    QVERIFY(!loadQuietly(window, {broken}));
    QCOMPARE(window.currentCase(), before);
    QVERIFY2(window.lastError().contains(QStringLiteral("broken.nii")),
             qPrintable(window.lastError()));
  }
};

QTEST_MAIN(MainWindowGLTest)
#include "MainWindowGLTest.moc"
