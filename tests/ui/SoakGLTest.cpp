// Soak: after a warm-up (see below), 10 000 random actions on the demo case through the window's
// real controls (sliders, spin boxes, check boxes and combo boxes of the docks, segment
// opacities, camera drags in the 3D view), with random undo and redo among them and a rendered
// frame every 50 actions. Then:
// - undoing everything gives back exactly the original visual state and the original image;
// - the heap in use is bounded: clearing the history returns it to within a few MiB of the start,
//   and each history entry costs less than a fixed amount;
// - under scripts/run-sanitized-tests.sh, ASan and LSan add that nothing crashed or leaked.
// The action sequence is seeded, so a failure can be replayed.
#include <malloc.h>
#include <QAbstractButton>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QPixmapCache>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QUndoStack>
#include <QtTest>
#include <random>

#include "RenderedFrame.h"
#include "TestData.h"
#include "ui/MainWindow.h"
#include "ui/RenderView.h"

#if defined(__SANITIZE_ADDRESS__)
// libasan exports it; GCC installs no header for it (clang's is sanitizer/allocator_interface.h).
extern "C" std::size_t __sanitizer_get_current_allocated_bytes();
#endif

using diaphane::ui::MainWindow;
using diaphane::ui::RenderView;

namespace {

// DIAPHANE_SOAK_ACTIONS may lower the count when replaying a failure; the suite runs 10 000.
const int kActions = qEnvironmentVariableIntValue("DIAPHANE_SOAK_ACTIONS") > 0
                         ? qEnvironmentVariableIntValue("DIAPHANE_SOAK_ACTIONS")
                         : 10000;
constexpr int kWarmUpOrbits = 1200;
constexpr int kWarmUpActions = 500;
constexpr int kRenderEvery = 50;
constexpr std::uint32_t kSeed = 20261213;

// Bytes of heap in use now (ASan keeps its own count; glibc's mallinfo2 otherwise). glibc serves
// a large block by mmap until one of its size is freed, and from the heap after: the mapped
// blocks count too, or a frame image moving from one to the other reads as a leak.
std::size_t heapInUse() {
#if defined(__SANITIZE_ADDRESS__)
  return __sanitizer_get_current_allocated_bytes();
#else
  const struct mallinfo2 heap = mallinfo2();
  return heap.uordblks + heap.hblkhd;
#endif
}

bool loadDemo(MainWindow& window) {
  QSignalSpy finished(&window, &MainWindow::loadFinished);
  window.openPaths(
      {QString::fromStdString(diaphane::test::repoPath("data/demo/demo.diaphane.json"))}, true);
  return finished.wait(120000) && finished.first().first().toBool();
}

using diaphane::test::renderedFrame;

// The controls whose changes are undoable visual-state edits.
struct Controls {
  std::vector<QSlider*> sliders;
  std::vector<QAbstractSpinBox*> spinBoxes;
  std::vector<QCheckBox*> checkBoxes;
  std::vector<QComboBox*> comboBoxes;
};

template <typename Widget>
void collect(QWidget* root, std::vector<Widget*>& into) {
  for (Widget* widget : root->findChildren<Widget*>()) into.push_back(widget);
}

Controls findControls(MainWindow& window) {
  Controls controls;
  auto* volumePanel = window.findChild<QWidget*>(QStringLiteral("volumePanel"));
  auto* casePanel = window.findChild<QWidget*>(QStringLiteral("casePanel"));
  if (volumePanel == nullptr || casePanel == nullptr) return controls;
  collect(volumePanel, controls.sliders);
  collect(volumePanel, controls.spinBoxes);
  collect(volumePanel, controls.checkBoxes);
  collect(volumePanel, controls.comboBoxes);
  for (QSlider* slider : casePanel->findChildren<QSlider*>()) {
    if (slider->objectName().startsWith(QStringLiteral("segmentOpacity")))
      controls.sliders.push_back(slider);
  }
  controls.comboBoxes.push_back(window.findChild<QComboBox*>(QStringLiteral("renderMode")));
  controls.checkBoxes.push_back(window.findChild<QCheckBox*>(QStringLiteral("gradientShading")));
  return controls;
}

class RandomActions {
 public:
  RandomActions(MainWindow& window, Controls controls)
      : window_(window),
        controls_(std::move(controls)),
        view_(window.findChild<RenderView*>(QStringLiteral("renderView"))) {}

  void step() {
    const int kind = uniform(0, 99);
    QUndoStack* history = window_.undoStack();
    if (kind < 12) {
      if (history->canUndo()) history->undo();
    } else if (kind < 18) {
      if (history->canRedo()) history->redo();
    } else if (kind < 50) {
      dragSlider(pick(controls_.sliders));
    } else if (kind < 70) {
      setSpinBox(pick(controls_.spinBoxes));
    } else if (kind < 80) {
      pick(controls_.checkBoxes)->click();
    } else if (kind < 92) {
      QComboBox* box = pick(controls_.comboBoxes);
      if (box->count() > 0) box->setCurrentIndex(uniform(0, box->count() - 1));
    } else {
      orbit();
    }
  }

  void orbit() {
    const QPoint centre = view_->rect().center();
    const QPoint to = centre + QPoint(uniform(-60, 60), uniform(-60, 60));
    QTest::mousePress(view_, Qt::LeftButton, Qt::NoModifier, centre);
    QTest::mouseMove(view_, to);
    QTest::mouseRelease(view_, Qt::LeftButton, Qt::NoModifier, to);
  }

 private:
  int uniform(int low, int high) {
    return std::uniform_int_distribution<int>(low, high)(generator_);
  }

  template <typename Widget>
  Widget* pick(const std::vector<Widget*>& widgets) {
    return widgets[static_cast<std::size_t>(uniform(0, static_cast<int>(widgets.size()) - 1))];
  }

  void dragSlider(QSlider* slider) {
    slider->setSliderDown(true);
    for (int i = uniform(1, 4); i > 0; --i)
      slider->setValue(uniform(slider->minimum(), slider->maximum()));
    slider->setSliderDown(false);
  }

  void setSpinBox(QAbstractSpinBox* box) {
    if (auto* whole = qobject_cast<QSpinBox*>(box)) {
      whole->setValue(
          uniform(whole->minimum(), std::min(whole->maximum(), whole->minimum() + 100000)));
    } else if (auto* real = qobject_cast<QDoubleSpinBox*>(box)) {
      const double fraction = uniform(0, 1000) / 1000.0;
      real->setValue(real->minimum() +
                     fraction * std::min(real->maximum() - real->minimum(), 1.0e5));
    }
    emit box->editingFinished();
  }

  MainWindow& window_;
  Controls controls_;
  RenderView* view_;
  std::mt19937 generator_{kSeed};
};

}  // namespace

struct Frames {
  int count = 0;
  int withGlErrors = 0;
};

class SoakGLTest : public QObject {
  Q_OBJECT

 private:
  // `count` random actions with a frame every kRenderEvery; the frames rendered and their errors.
  Frames runActions(RandomActions& actions, RenderView* view, int count) {
    Frames frames;
    const QMetaObject::Connection counting =
        connect(view, &RenderView::frameRendered, this,
                [&frames](const diaphane::render::FrameStatistics& statistics) {
                  ++frames.count;
                  if (statistics.glErrors != 0) ++frames.withGlErrors;
                });
    for (int i = 1; i <= count; ++i) {
      actions.step();
      if (i % kRenderEvery == 0) (void)renderedFrame(view);
    }
    disconnect(counting);
    return frames;
  }

  // The heap once deferred deletions ran and a frame was drawn. Qt's style keeps the pixmaps of
  // the widget states it drew, up to QPixmapCache's limit of 10 MiB: the random actions reach
  // new ones, so the cache is emptied before each measure.
  static std::size_t settledHeap(RenderView* view) {
    QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
    QCoreApplication::processEvents();
    (void)renderedFrame(view);
    QPixmapCache::clear();
    return heapInUse();
  }

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void tenThousandRandomActionsUndoToTheStart() {
    MainWindow window;
    window.resize(720, 480);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(loadDemo(window));
    auto* view = window.findChild<RenderView*>(QStringLiteral("renderView"));
    QVERIFY(view != nullptr);
    Controls controls = findControls(window);
    QVERIFY(controls.sliders.size() > 5 && !controls.spinBoxes.empty() &&
            controls.checkBoxes.size() > 1 && controls.comboBoxes.size() > 1);
    QUndoStack* history = window.undoStack();
    // Every frame at full quality: the cheaper frames' sizes and steps follow the machine's
    // load of the moment, and each new one leaves the driver's caches a little larger, which a
    // busy CI machine turned into megabytes the history never held. The progressive frames
    // have tests of their own (IncrementalFrameGLTest, WorkstationGLTest).
    view->setFrameBudget(1.0e9);

    const diaphane::VisualState original = window.currentCase()->visualState;
    const QImage before = renderedFrame(view);
    RandomActions actions(window, std::move(controls));

    // Warm-up: llvmpipe keeps compiled variants for the states that new camera views reach, up
    // to its own limit: heaptrack put the heap that outlives a cleared history inside
    // swrast_dri.so, under the list pass's draws; it grew by 12.9 MiB over the first 1 078
    // camera drags and by 2.6 MiB over the next 5 354. The bound below is on what grows after it.
    // The resolve compiles gradient shading as a variant of its own (for each local sort size
    // the lists reach), kept for the next frames like llvmpipe's: the warm-up runs once more
    // with shading on, so that those programs are in place before the heap is measured.
    for (const bool shaded : {false, true}) {
      // The shaded pass is shorter: llvmpipe's own variants are warm by then (the soak runs
      // under the sanitizers too, where every action is several times slower).
      const int share = shaded ? 4 : 1;
      if (shaded) window.findChild<QCheckBox*>(QStringLiteral("gradientShading"))->click();
      for (int i = 0; i < kWarmUpOrbits / share; ++i) actions.orbit();
      runActions(actions, view, kWarmUpActions / share);
    }
    history->setIndex(0);
    QVERIFY2(window.currentCase()->visualState == original,
             "undoing the warm-up did not restore the state");
    history->clear();
    const std::size_t heapAtStart = settledHeap(view);

    const Frames frames = runActions(actions, view, kActions);
    QVERIFY2(frames.count >= kActions / kRenderEvery, qPrintable(QString::number(frames.count)));
    QCOMPARE(frames.withGlErrors, 0);
    const int entries = history->count();
    const std::size_t heapAfterActions = heapInUse();
    qInfo("%d actions: %d history entries, %d frames; heap %.1f -> %.1f MiB", kActions, entries,
          frames.count, static_cast<double>(heapAtStart) / 1048576.0,
          static_cast<double>(heapAfterActions) / 1048576.0);

    history->setIndex(0);
    QVERIFY2(window.currentCase()->visualState == original,
             "undoing every action did not restore the state");
    QCOMPARE(renderedFrame(view), before);

    // Memory: what the history holds, and nothing more once it is cleared.
    const double perEntryKib =
        entries > 0 ? static_cast<double>(
                          heapAfterActions > heapAtStart ? heapAfterActions - heapAtStart : 0) /
                          1024.0 / entries
                    : 0.0;
    history->clear();
    const double leftMib =
        (static_cast<double>(settledHeap(view)) - static_cast<double>(heapAtStart)) / 1048576.0;
    qInfo(
        "%.1f KiB per history entry; %.2f MiB more than after the warm-up once the history is "
        "cleared",
        perEntryKib, leftMib);
    QVERIFY2(perEntryKib < 64.0, qPrintable(QString::number(perEntryKib)));
    QVERIFY2(leftMib < 8.0, qPrintable(QString::number(leftMib)));
  }
};

// Under the sanitizers the soak takes minutes: past Qt Test's default limit of 5 per function.
int main(int argc, char** argv) {
  if (!qEnvironmentVariableIsSet("QTEST_FUNCTION_TIMEOUT"))
    qputenv("QTEST_FUNCTION_TIMEOUT", "1500000");
  QApplication application(argc, argv);
  SoakGLTest test;
  return QTest::qExec(&test, argc, argv);
}
#include "SoakGLTest.moc"
