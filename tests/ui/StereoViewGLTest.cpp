// Desktop stereo in the workstation, on the demo case:
// - the View menu's Stereo entries and the Render dock's stereo box are one choice, remembered
//   with the interpupillary distance in the settings;
// - the 3D view draws the pair: side by side with no eye distance both halves are the mono frame
//   of a view half as wide, byte for byte, and with 63 mm they differ; an anaglyph with no eye
//   distance is the mono frame;
// - side by side, a click picks with the camera of the half it falls in, and the crosshair is
//   drawn in both halves.
// (That each eye is exactly the mono frame of its offset camera is render.StereoGLTest.)
#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QMenu>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QVBoxLayout>
#include <QtTest>

#include "RenderedFrame.h"
#include "TestData.h"
#include "io/CaseLoader.h"
#include "model/Diagnostics.h"
#include "ui/CrosshairOverlay.h"
#include "ui/MainWindow.h"
#include "ui/RenderPanel.h"
#include "ui/RenderView.h"

using namespace diaphane;
using diaphane::render::StereoMode;
using diaphane::test::renderedFrame;
using diaphane::ui::RenderView;

namespace {

constexpr QSize kViewSize{320, 240};

// A top-level window holding the view at a fixed size, shown.
std::unique_ptr<QWidget> showInWindow(RenderView* view, QSize size) {
  auto window = std::make_unique<QWidget>();
  auto* layout = new QVBoxLayout(window.get());
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(view);
  view->setFixedSize(size);
  window->show();
  if (!QTest::qWaitForWindowExposed(window.get())) return nullptr;
  return window;
}

QAction* stereoAction(ui::MainWindow& window, const QString& text) {
  auto* menu = window.findChild<QMenu*>(QStringLiteral("stereoMenu"));
  if (menu == nullptr) return nullptr;
  for (QAction* action : menu->actions()) {
    if (action->text() == text) return action;
  }
  return nullptr;
}

}  // namespace

class StereoViewGLTest : public QObject {
  Q_OBJECT

  Case demo_;

  // The view showing the demo case from the anterior camera, in its own window.
  struct ShownView {
    RenderView* view = nullptr;
    std::unique_ptr<QWidget> window;
  };
  ShownView showDemo(QSize size) {
    ShownView shown;
    shown.view = new RenderView;
    shown.view->setCase(&demo_);
    shown.window = showInWindow(shown.view, size);
    return shown;
  }

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    Diagnostics diagnostics;
    demo_ = CaseLoader::open({test::repoPath("data/demo/demo.diaphane.json")}, diagnostics);
    demo_.syncAppearances();
    QVERIFY(!demo_.segments.empty());
  }

  void theMenuAndTheRenderDockAreOneChoice() {
    QSettings().clear();
    ui::MainWindow window;
    auto* box = window.findChild<QComboBox*>(QStringLiteral("stereoMode"));
    auto* distance = window.findChild<QDoubleSpinBox*>(QStringLiteral("interpupillaryDistance"));
    auto* view = window.findChild<RenderView*>(QStringLiteral("renderView"));
    QVERIFY(box != nullptr && distance != nullptr && view != nullptr);
    QCOMPARE(view->stereoMode(), StereoMode::Off);
    QCOMPARE(distance->value(), 63.0);
    // (The dock is disabled until a case is open: what is asked is the box's own state.)
    auto* panel = window.findChild<ui::RenderPanel*>();
    QVERIFY(!distance->isEnabledTo(panel));
    QAction* sideBySide = stereoAction(window, QStringLiteral("&Side by side"));
    QAction* anaglyph = stereoAction(window, QStringLiteral("&Anaglyph (red-cyan)"));
    QVERIFY(sideBySide != nullptr && anaglyph != nullptr);
    sideBySide->trigger();
    QCOMPARE(box->currentIndex(), 1);
    QCOMPARE(view->stereoMode(), StereoMode::SideBySide);
    QVERIFY(distance->isEnabledTo(panel));
    box->setCurrentIndex(2);
    QCOMPARE(view->stereoMode(), StereoMode::Anaglyph);
    QVERIFY(anaglyph->isChecked());
    QVERIFY(!sideBySide->isChecked());
    distance->setValue(58.5);
    QCOMPARE(view->interpupillaryMm(), 58.5);
    // The next window (the next session) starts as this one was left.
    ui::MainWindow next;
    QCOMPARE(next.findChild<RenderView*>(QStringLiteral("renderView"))->stereoMode(),
             StereoMode::Anaglyph);
    QCOMPARE(next.findChild<RenderView*>(QStringLiteral("renderView"))->interpupillaryMm(), 58.5);
    QVERIFY(stereoAction(next, QStringLiteral("&Anaglyph (red-cyan)"))->isChecked());
    // A settings file edited by hand: an unknown mode is off, a distance out of range clamped.
    QSettings().setValue(QStringLiteral("view/stereoMode"), QStringLiteral("hologram"));
    QSettings().setValue(QStringLiteral("view/interpupillaryMm"), 1e9);
    ui::RenderPanel edited;
    QCOMPARE(edited.stereoMode(), StereoMode::Off);
    QCOMPARE(edited.interpupillaryMm(), 100.0);
    QSettings().clear();
  }

  void sideBySideHalvesAreMonoFramesOfHalfTheWidth() {
    ShownView stereo = showDemo(kViewSize);
    QVERIFY(stereo.window != nullptr);
    stereo.view->setStereo(StereoMode::SideBySide, 0.0);
    const QImage pair = renderedFrame(stereo.view);
    if (!stereo.view->rendererError().isEmpty()) QSKIP(qPrintable(stereo.view->rendererError()));
    QCOMPARE(stereo.view->statistics().glErrors, 0U);
    const int half = kViewSize.width() / 2;
    const QImage left = pair.copy(0, 0, half, kViewSize.height());
    const QImage right = pair.copy(half, 0, half, kViewSize.height());
    QCOMPARE(left, right);

    ShownView mono = showDemo({half, kViewSize.height()});
    QVERIFY(mono.window != nullptr);
    mono.view->showCamera(stereo.view->camera());  // the default framing depends on the aspect
    const QImage monoFrame = renderedFrame(mono.view);
    QCOMPARE(left, monoFrame);

    stereo.view->setStereo(StereoMode::SideBySide, 63.0);
    const QImage apart = renderedFrame(stereo.view);
    QVERIFY(apart.copy(0, 0, half, kViewSize.height()) !=
            apart.copy(half, 0, half, kViewSize.height()));
  }

  void anaglyphWithNoEyeDistanceIsTheMonoFrame() {
    ShownView shown = showDemo(kViewSize);
    QVERIFY(shown.window != nullptr);
    const QImage mono = renderedFrame(shown.view);
    if (!shown.view->rendererError().isEmpty()) QSKIP(qPrintable(shown.view->rendererError()));
    shown.view->setStereo(StereoMode::Anaglyph, 0.0);
    QCOMPARE(renderedFrame(shown.view), mono);
    shown.view->setStereo(StereoMode::Anaglyph, 63.0);
    const QImage apart = renderedFrame(shown.view);
    QCOMPARE(shown.view->statistics().glErrors, 0U);
    QVERIFY(apart != mono);
  }

  void sideBySidePicksInTheHalfClickedAndDrawsTheCrosshairTwice() {
    ShownView shown = showDemo(kViewSize);
    QVERIFY(shown.window != nullptr);
    renderedFrame(shown.view);
    if (!shown.view->rendererError().isEmpty()) QSKIP(qPrintable(shown.view->rendererError()));
    // A segment point under the middle of the mono view.
    glm::dvec3 point(0.0);
    const QPointF centre(kViewSize.width() / 2.0, kViewSize.height() / 2.0);
    const int segment = shown.view->segmentAt(centre, &point);
    QVERIFY(segment >= 0);
    shown.view->setCrosshair(point);
    const auto* overlay = shown.view->findChild<ui::CrosshairOverlay*>();
    QVERIFY(overlay != nullptr);
    const std::size_t monoArms = overlay->arms().size();
    QVERIFY(monoArms > 0);

    shown.view->setStereo(StereoMode::SideBySide, 0.0);
    renderedFrame(shown.view);
    QCOMPARE(overlay->arms().size(), 2 * monoArms);
    const auto inLeft = shown.view->toWidget(point);
    QVERIFY(inLeft.has_value());
    QVERIFY(inLeft->x() < kViewSize.width() / 2.0);
    // With no eye distance the right half is the left one moved by half the width.
    const QPointF inRight = *inLeft + QPointF(kViewSize.width() / 2.0, 0.0);
    glm::dvec3 pickedLeft(0.0);
    glm::dvec3 pickedRight(0.0);
    QCOMPARE(shown.view->segmentAt(*inLeft, &pickedLeft), segment);
    QCOMPARE(shown.view->segmentAt(inRight, &pickedRight), segment);
    QVERIFY(glm::distance(pickedLeft, point) < 2.0);
    QVERIFY(glm::distance(pickedRight, pickedLeft) < 1e-6);
    // With the eyes apart, each half still picks the point under it with its own camera.
    shown.view->setStereo(StereoMode::SideBySide, 63.0);
    const auto apartLeft = shown.view->toWidget(point);
    QVERIFY(apartLeft.has_value());
    glm::dvec3 pickedApart(0.0);
    QCOMPARE(shown.view->segmentAt(*apartLeft, &pickedApart), segment);
    QVERIFY(glm::distance(pickedApart, point) < 2.0);
  }
};

QTEST_MAIN(StereoViewGLTest)
#include "StereoViewGLTest.moc"
