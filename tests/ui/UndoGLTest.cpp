// The view tools are undoable: a slider drag is one history entry, undo restores the state and
// the 3D image (and the window's modified mark), redo re-applies, a value dragged back to its
// start leaves no entry, and the edited state survives a save and reopen. Drives the real
// widgets of the window on the demo case.
#include <QComboBox>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include "RenderedFrame.h"
#include "TestData.h"
#include "io/CaseFile.h"
#include "model/Diagnostics.h"
#include "ui/MainWindow.h"
#include "ui/RenderView.h"

using diaphane::ui::MainWindow;

namespace {

bool loadDemo(MainWindow& window) {
  QSignalSpy finished(&window, &MainWindow::loadFinished);
  window.openPaths(
      {QString::fromStdString(diaphane::test::repoPath("data/demo/demo.diaphane.json"))}, true);
  return finished.wait(120000) && finished.first().first().toBool();
}

using diaphane::test::renderedFrame;

// A drag: press, several values, release.
void drag(QSlider* slider, const std::vector<int>& values) {
  slider->setSliderDown(true);
  for (const int value : values) slider->setValue(value);
  slider->setSliderDown(false);
}

}  // namespace

class UndoGLTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void aSliderDragIsOneEntryAndUndoRestoresTheImage() {
    MainWindow window;
    window.resize(1000, 700);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(loadDemo(window));
    auto* view = window.findChild<diaphane::ui::RenderView*>(QStringLiteral("renderView"));
    auto* level = window.findChild<QSlider*>(QStringLiteral("windowLevel"));
    auto* mode = window.findChild<QComboBox*>(QStringLiteral("renderMode"));
    QVERIFY(view != nullptr && level != nullptr && mode != nullptr);
    QUndoStack* history = window.undoStack();
    const diaphane::VisualState original = window.currentCase()->visualState;
    const QImage before = renderedFrame(view);

    // The volume mode shows the window: switch to it, then drag the level.
    mode->setCurrentIndex(2);
    QCOMPARE(window.currentCase()->visualState.renderMode, diaphane::RenderMode::VolumeOnly);
    const QImage volume = renderedFrame(view);
    QVERIFY(volume != before);
    drag(level, {60, 90, 120, 150});
    QCOMPARE(history->count(), 2);  // the mode, then one entry for the whole drag
    QCOMPARE(window.currentCase()->visualState.windowing.level, 150.0);
    QVERIFY(window.isWindowModified());
    const QImage dragged = renderedFrame(view);
    QVERIFY(dragged != volume);

    history->undo();
    QCOMPARE(window.currentCase()->visualState.windowing.level, original.windowing.level);
    QCOMPARE(level->value(), static_cast<int>(original.windowing.level));
    QCOMPARE(renderedFrame(view), volume);
    history->undo();
    QVERIFY(window.currentCase()->visualState == original);
    QCOMPARE(renderedFrame(view), before);
    QVERIFY(!window.isWindowModified());
    history->redo();
    history->redo();
    QCOMPARE(window.currentCase()->visualState.windowing.level, 150.0);
    QCOMPARE(renderedFrame(view), dragged);

    // A drag that ends where it started leaves no entry.
    const int entries = history->count();
    drag(level, {200, 150});
    QCOMPARE(history->count(), entries);
  }

  void aSavedStateReopensTheSame() {
    MainWindow window;
    QVERIFY(loadDemo(window));
    auto* width = window.findChild<QSlider*>(QStringLiteral("windowWidth"));
    QVERIFY(width != nullptr);
    drag(width, {500, 700});
    QVERIFY(!window.undoStack()->isClean());
    QTemporaryDir folder;
    const std::string path = folder.filePath(QStringLiteral("saved.diaphane.json")).toStdString();
    diaphane::CaseFile::write(*window.currentCase(), path);
    diaphane::Diagnostics diagnostics;
    const diaphane::Case reopened = diaphane::CaseFile::readManifest(path, diagnostics);
    QCOMPARE(reopened.visualState.windowing.width, 700.0);
    QVERIFY(reopened.visualState.transferFunction ==
            window.currentCase()->visualState.transferFunction);
  }
};

QTEST_MAIN(UndoGLTest)
#include "UndoGLTest.moc"
