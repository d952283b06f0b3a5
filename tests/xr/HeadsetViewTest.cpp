// The workstation's headset entry (View ▸ Headset), with the real Khronos loader:
// - with no runtime installed the entry is disabled and its tooltip says why;
// - with the test double of a runtime it starts a session on the 3D view's own GL context: the
//   runtime receives frames, the view mirrors them, and the head moves the view's camera;
// - switched off, the session ends through the runtime, and the last head view is one undoable
//   camera edit (undo brings back the camera from before the session).
#include <QAction>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include "MainWindow.h"
#include "RenderView.h"
#include "TestData.h"
#include "XrTestRuntime.h"

using namespace diaphane;
using diaphane::ui::MainWindow;
using diaphane::ui::RenderView;

namespace {

bool openDemo(MainWindow& window) {
  QSignalSpy finished(&window, &MainWindow::loadFinished);
  window.openPaths({QString::fromStdString(test::repoPath("data/demo/demo.diaphane.json"))}, true);
  return finished.wait(120000) && finished.first().first().toBool();
}

}  // namespace

class HeadsetViewTest : public QObject {
  Q_OBJECT
  QTemporaryDir folder_;

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    qunsetenv("DIAPHANE_VERBOSE");
  }

  void withNoRuntimeTheEntryIsDisabledAndSaysWhy() {
    test::selectNoXrRuntime(folder_);
    MainWindow window;
    auto* headset = window.findChild<QAction*>(QStringLiteral("headsetAction"));
    QVERIFY(headset != nullptr);
    QVERIFY(!headset->isEnabled());
    QVERIFY2(headset->toolTip().contains(QStringLiteral("No OpenXR runtime")), qPrintable(headset->toolTip()));
    QVERIFY(headset->toolTip().contains(QStringLiteral("XR_ERROR_RUNTIME_UNAVAILABLE")));
  }

  void theHeadsetShowsTheCaseAndTheHeadMovesTheView() {
    QString error;
    TestXrRuntimeControl* runtime = test::selectTestXrRuntime(error);
    QVERIFY2(runtime != nullptr, qPrintable(error));
    runtime->reset();
    MainWindow window;
    window.resize(1200, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(openDemo(window));
    auto* view = window.findChild<RenderView*>(QStringLiteral("renderView"));
    QSignalSpy rendered(view, &RenderView::frameRendered);
    QVERIFY(rendered.wait(60000));
    if (!view->rendererError().isEmpty()) QSKIP(qPrintable(view->rendererError()));
    auto* headset = window.findChild<QAction*>(QStringLiteral("headsetAction"));
    QVERIFY(headset->isEnabled());
    const Camera before = view->camera();
    const int edits = window.undoStack()->count();

    headset->trigger();
    QVERIFY(view->headsetActive());
    QTRY_VERIFY_WITH_TIMEOUT(runtime->framesSubmitted >= 2, 60000);
    // The case stands 0.6 m ahead of the head, which now is the view's camera.
    const Camera head = view->camera();
    QVERIFY(std::abs(glm::distance(head.position, head.focalPoint) - 600.0) < 1e-6);
    QVERIFY(std::abs(glm::distance(head.focalPoint, before.focalPoint)) < 1e-6);
    // The mirror is the left eye: not an empty frame.
    const QImage mirror = view->grabFramebuffer();
    int lit = 0;
    for (int y = 0; y < mirror.height(); y += 4) {
      for (int x = 0; x < mirror.width(); x += 4) lit += qGray(mirror.pixel(x, y)) > 40 ? 1 : 0;
    }
    QVERIFY2(lit > 100, qPrintable(QString::number(lit)));

    runtime->head.position.x += 0.05F;  // a step of 5 cm to the right
    const int submitted = runtime->framesSubmitted;
    QTRY_VERIFY_WITH_TIMEOUT(runtime->framesSubmitted >= submitted + 2, 60000);
    QVERIFY(std::abs(glm::distance(view->camera().position, head.position) - 50.0) < 1e-3);
    QCOMPARE(window.undoStack()->count(), edits);  // the head's motion is not a stream of edits

    QSignalSpy ended(view, &RenderView::headsetEnded);
    headset->trigger();
    QVERIFY(ended.wait(60000));
    QCOMPARE(ended.first().first().toString(), QString());
    QVERIFY(!view->headsetActive());
    QVERIFY(!headset->isChecked());
    QCOMPARE(window.undoStack()->count(), edits + 1);
    QCOMPARE(window.undoStack()->text(edits), QStringLiteral("Headset view"));
    window.undoStack()->undo();
    QVERIFY(glm::distance(view->camera().position, before.position) < 1e-9);
    QVERIFY2(runtime->violations.empty(), runtime->violations.empty() ? "" : runtime->violations.front().c_str());
  }
};

QTEST_MAIN(HeadsetViewTest)
#include "HeadsetViewTest.moc"
