// The window opens the bundled demo case in the background and shows it; a failed load reports
// the file and the reason and leaves the open case untouched.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QLineEdit>
#include <QTreeWidget>
#include <QtTest>
#include <fstream>

#include "FrameStatusText.h"
#include "MainWindow.h"
#include "RenderView.h"
#include "SliceView.h"
#include "TestData.h"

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

}  // namespace

class MainWindowTest : public QObject {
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
    for (int i = 0; i < list->topLevelItemCount(); ++i) visible += list->topLevelItem(i)->isHidden() ? 0 : 1;
    QCOMPARE(visible, 1);
    auto* slices = window.findChild<diaphane::ui::SliceView*>(QStringLiteral("sliceViewAxial"));
    QVERIFY(slices != nullptr);
    QCOMPARE(slices->sliceCount(), shown->volume->dimensions().z);
  }

  void theThreeDViewRendersTheCase() {
    MainWindow window;
    window.resize(1000, 700);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(loadQuietly(window, {demoCase()}));
    auto* view = window.findChild<diaphane::ui::RenderView*>(QStringLiteral("renderView"));
    QVERIFY(view != nullptr);
    QSignalSpy rendered(view, &diaphane::ui::RenderView::frameRendered);
    view->update();
    QVERIFY(rendered.wait(60000));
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
    QVERIFY2(withLists.text.contains(QStringLiteral("85691 fragments")), qPrintable(withLists.text));
    QVERIFY(!withLists.warning);
    diaphane::render::FrameStatistics opaque;
    opaque.opaqueSurfacesOnly = true;
    opaque.totalGpuMs = 147.0;
    opaque.depthPassMs = 45.0;
    opaque.resolvePassMs = 102.0;
    const auto surfaces = diaphane::ui::FrameStatusText::describe(opaque);
    QVERIFY2(surfaces.text.contains(QStringLiteral("surfaces 45")) && surfaces.text.contains(QStringLiteral("no fragment lists")),
             qPrintable(surfaces.text));
    QVERIFY(!surfaces.text.contains(QStringLiteral("fragments,")));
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
    QVERIFY2(window.lastError().contains(QStringLiteral("broken.nii")), qPrintable(window.lastError()));
  }
};

QTEST_MAIN(MainWindowTest)
#include "MainWindowTest.moc"
