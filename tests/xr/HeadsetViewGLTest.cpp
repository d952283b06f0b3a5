// The workstation's headset entry (View ▸ Headset), with the real Khronos loader:
// - with no runtime installed the entry is disabled and its tooltip says why;
// - with the test double of a runtime it starts a session on the 3D view's own GL context: the
//   runtime receives frames, the view mirrors them, and the head moves the view's camera;
// - the controllers, as in the paper's Fig. 7: a squeeze moves the ROI with the hand (one grab,
//   one history entry), the trigger hides the segment the pointer is on, the undo button undoes;
// - each eye keeps to its share of the display period: with a period no frame can meet, the
//   headset's frames drop to the cheapest quality; with an ample one they stay at full quality;
// - switched off, the session ends through the runtime, and the last head view is one undoable
//   camera edit (undo brings back the camera from before the session).
#include <QAction>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include "TestData.h"
#include "XrTestRuntime.h"
#include "model/FrameBudget.h"
#include "ui/MainWindow.h"
#include "ui/RenderView.h"

using namespace diaphane;
using diaphane::ui::MainWindow;
using diaphane::ui::RenderView;

namespace {

// Lets the session run `count` more frames.
bool runFrames(const TestXrRuntimeControl& runtime, int count) {
  const int target = runtime.framesSubmitted + count;
  for (int waited = 0; waited < 600 && runtime.framesSubmitted < target; ++waited)
    QTest::qWait(100);
  return runtime.framesSubmitted >= target;
}

bool openDemo(MainWindow& window) {
  QSignalSpy finished(&window, &MainWindow::loadFinished);
  window.openPaths({QString::fromStdString(test::repoPath("data/demo/demo.diaphane.json"))}, true);
  return finished.wait(120000) && finished.first().first().toBool();
}

}  // namespace

class HeadsetViewGLTest : public QObject {
  Q_OBJECT
  QTemporaryDir folder_;
  int segmentInTheMiddle_ = -1;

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
    QVERIFY2(headset->toolTip().contains(QStringLiteral("No OpenXR runtime")),
             qPrintable(headset->toolTip()));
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
    segmentInTheMiddle_ = view->segmentAt(QPointF(view->width() / 2.0, view->height() / 2.0));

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

    // The right controller squeezes, moves 10 cm to the right in two steps, and lets go.
    const RegionOfInterest roiBefore = window.currentCase()->visualState.roi;
    const glm::dvec3 desktopRight =
        glm::normalize(glm::cross(before.focalPoint - before.position, before.viewUp));
    TestXrHand& right = runtime->hands[1];
    right.tracked = true;
    right.pose = {{0.0F, 0.0F, 0.0F, 1.0F}, {0.1F, 1.4F, -0.4F}};
    right.squeeze = true;
    QVERIFY(runFrames(*runtime, 2));
    right.pose.position.x += 0.05F;
    QVERIFY(runFrames(*runtime, 2));
    right.pose.position.x += 0.05F;
    QVERIFY(runFrames(*runtime, 2));
    right.squeeze = false;
    QVERIFY(runFrames(*runtime, 2));
    const RegionOfInterest moved = window.currentCase()->visualState.roi;
    QVERIFY(moved.enabled);
    QVERIFY2(glm::distance(moved.center, roiBefore.center + desktopRight * 100.0) < 0.01,
             qPrintable(QString::number(glm::distance(moved.center, roiBefore.center))));
    QCOMPARE(window.undoStack()->count(), edits + 1);
    QCOMPARE(window.undoStack()->text(edits), QStringLiteral("Move ROI (headset)"));

    // The pointer from where the head started, straight ahead: the segment at the middle of the
    // desktop view before the session. A trigger press hides it; the undo button brings it back.
    const int pointed = segmentInTheMiddle_;
    QVERIFY(pointed >= 0);
    right.pose = {{0.0F, 0.0F, 0.0F, 1.0F}, {0.0F, 1.6F, 0.0F}};
    right.trigger = true;
    QVERIFY(runFrames(*runtime, 2));
    right.trigger = false;
    QVERIFY(runFrames(*runtime, 2));
    QVERIFY(!window.currentCase()->visualState.segments[static_cast<std::size_t>(pointed)].visible);
    QCOMPARE(window.undoStack()->count(), edits + 2);
    right.button = true;
    QVERIFY(runFrames(*runtime, 2));
    right.button = false;
    QVERIFY(runFrames(*runtime, 2));
    QVERIFY(window.currentCase()->visualState.segments[static_cast<std::size_t>(pointed)].visible);
    QCOMPARE(window.undoStack()->index(), edits + 1);
    right.tracked = false;

    // An ample display period (10 s, ample even on a busy machine): full quality. One of 1 µs:
    // down to the cheapest.
    QVERIFY(view->headsetQualityLevel() >= 0);
    runtime->displayPeriodNanoseconds = 10'000'000'000;
    QVERIFY(runFrames(*runtime, 2 + 30 * static_cast<int>(FrameBudget::kLevels)));
    QCOMPARE(view->headsetQualityLevel(), 0);
    runtime->displayPeriodNanoseconds = 1000;
    QVERIFY(runFrames(*runtime, static_cast<int>(FrameBudget::kLevels) + 1));
    QCOMPARE(view->headsetQualityLevel(), static_cast<int>(FrameBudget::kLevels) - 1);
    runtime->displayPeriodNanoseconds = 11'111'111;

    QSignalSpy ended(view, &RenderView::headsetEnded);
    headset->trigger();
    QVERIFY(ended.wait(60000));
    QCOMPARE(ended.first().first().toString(), QString());
    QVERIFY(!view->headsetActive());
    QVERIFY(!headset->isChecked());
    // Ending truncates the undone entry: the ROI move, then the head view.
    QCOMPARE(window.undoStack()->count(), edits + 2);
    QCOMPARE(window.undoStack()->text(edits + 1), QStringLiteral("Headset view"));
    window.undoStack()->undo();
    QVERIFY(glm::distance(view->camera().position, before.position) < 1e-9);
    QVERIFY2(runtime->violations.empty(),
             runtime->violations.empty() ? "" : runtime->violations.front().c_str());
  }
};

QTEST_MAIN(HeadsetViewGLTest)
#include "HeadsetViewGLTest.moc"
