// The 3D view survives the loss of its GL context: moved into another top-level window (which,
// as Qt documents for QOpenGLWidget, destroys its context and creates a new one), the view
// releases every GL object in the old context, builds renderer, shaders, buffers, textures, the
// uploaded case and its classification again in the new one, and the next frame is byte for
// byte the frame before (same GL implementation, same inputs: the renderer is deterministic).
// Its warning about a volume resampled to fit the GPU is shown over the frame and survives too.
#include <QLabel>
#include <QOpenGLContext>
#include <QSignalSpy>
#include <QVBoxLayout>
#include <QtTest>

#include "RenderedFrame.h"
#include "TestData.h"
#include "io/CaseLoader.h"
#include "model/Diagnostics.h"
#include "ui/RenderView.h"

using namespace diaphane;
using diaphane::test::renderedFrame;
using diaphane::ui::RenderView;

namespace {

constexpr QSize kViewSize{320, 240};

// A top-level window holding the view at a fixed size.
std::unique_ptr<QWidget> windowFor(RenderView* view) {
  auto window = std::make_unique<QWidget>();
  auto* layout = new QVBoxLayout(window.get());
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(view);
  view->setFixedSize(kViewSize);
  return window;
}

}  // namespace

class ContextLossGLTest : public QObject {
  Q_OBJECT

  Case demo_;

  // Moves the view into a new top-level window and waits for its first frame there.
  std::unique_ptr<QWidget> moveToNewWindow(RenderView* view) {
    std::unique_ptr<QWidget> window = windowFor(view);
    window->show();
    view->show();
    if (!QTest::qWaitForWindowExposed(window.get())) return nullptr;
    return window;
  }

 private slots:
  void initTestCase() {
    Diagnostics diagnostics;
    demo_ = CaseLoader::open({test::repoPath("data/demo/demo.diaphane.json")}, diagnostics);
    demo_.syncAppearances();
    QVERIFY(demo_.volume != nullptr);
    QVERIFY(!demo_.segments.empty());
  }

  void aNewContextRendersTheSameFrame() {
    auto* view = new RenderView;
    std::unique_ptr<QWidget> first = windowFor(view);
    view->setCase(&demo_);
    first->show();
    QVERIFY(QTest::qWaitForWindowExposed(first.get()));
    const QImage before = renderedFrame(view);
    if (!view->rendererError().isEmpty()) QSKIP(qPrintable(view->rendererError()));
    QVERIFY(!before.isNull());
    QCOMPARE(view->statistics().glErrors, 0U);
    const std::uint64_t volumeBytes = demo_.volume->voxelCount() * sizeof(float);
    QVERIFY(view->statistics().textureBytes > volumeBytes);  // the case really is on the GPU
    QCOMPARE(view->glBuildCount(), 1);
    QPointer<QOpenGLContext> oldContext = view->context();
    QSignalSpy destroyed(oldContext.data(), &QOpenGLContext::aboutToBeDestroyed);

    std::unique_ptr<QWidget> second = moveToNewWindow(view);
    QVERIFY(second != nullptr);
    first.reset();
    const QImage after = renderedFrame(view);
    QCOMPARE(destroyed.count(), 1);  // the old context really went away
    QCOMPARE(view->glBuildCount(), 2);
    QCOMPARE(view->statistics().glErrors, 0U);
    QVERIFY(view->statistics().textureBytes > volumeBytes);
    QCOMPARE(after.size(), before.size());
    QVERIFY2(after == before, "the frame in the new context differs from the frame before");
  }

  // The recovery after a GPU reset: a new context in the same window, through the same path as a
  // reparent; the next frame again equals the frame before.
  void aRecreatedContextRendersTheSameFrame() {
    auto* view = new RenderView;
    std::unique_ptr<QWidget> window = windowFor(view);
    view->setCase(&demo_);
    window->show();
    QVERIFY(QTest::qWaitForWindowExposed(window.get()));
    const QImage before = renderedFrame(view);
    if (!view->rendererError().isEmpty()) QSKIP(qPrintable(view->rendererError()));
    QPointer<QOpenGLContext> oldContext = view->context();
    QSignalSpy destroyed(oldContext.data(), &QOpenGLContext::aboutToBeDestroyed);
    view->recreateContext();
    const QImage after = renderedFrame(view);
    QCOMPARE(destroyed.count(), 1);
    QCOMPARE(view->glBuildCount(), 2);
    QCOMPARE(view->statistics().glErrors, 0U);
    QVERIFY(view->statistics().textureBytes > demo_.volume->voxelCount() * sizeof(float));
    QVERIFY2(after == before, "the frame in the recreated context differs from the frame before");
  }

  // A cap below the demo volume's size: the view says, over the frame, that it shows a resampled
  // volume, and says it again after its context was rebuilt; without the cap the warning goes.
  void aResampledVolumeIsShownWithAWarning() {
    auto* view = new RenderView;
    std::unique_ptr<QWidget> first = windowFor(view);
    view->setCase(&demo_);
    render::RendererSettings capped;
    const glm::ivec3 dims = demo_.volume->dimensions();
    capped.max3dTextureSize = std::max({dims.x, dims.y, dims.z}) / 2;
    view->setRendererSettings(capped);
    QSignalSpy warnings(view, &RenderView::gpuWarningChanged);
    first->show();
    QVERIFY(QTest::qWaitForWindowExposed(first.get()));
    (void)renderedFrame(view);
    if (!view->rendererError().isEmpty()) QSKIP(qPrintable(view->rendererError()));
    QVERIFY(view->statistics().volumeResampled);
    QVERIFY(!view->gpuWarning().isEmpty());
    QVERIFY(view->gpuWarning().contains(QString::number(dims.x)));
    QCOMPARE(warnings.count(), 1);
    auto* label = view->findChild<QLabel*>(QStringLiteral("gpuWarning"));
    QVERIFY(label != nullptr && label->isVisible());
    QCOMPARE(label->text(), view->gpuWarning());

    std::unique_ptr<QWidget> second = moveToNewWindow(view);
    QVERIFY(second != nullptr);
    first.reset();
    (void)renderedFrame(view);
    QCOMPARE(view->glBuildCount(), 2);
    QVERIFY(view->statistics().volumeResampled);
    QVERIFY(label->isVisible());

    view->setRendererSettings({});
    (void)renderedFrame(view);
    QVERIFY(!view->statistics().volumeResampled);
    QVERIFY(view->gpuWarning().isEmpty());
    QVERIFY(!label->isVisible());
  }
};

QTEST_MAIN(ContextLossGLTest)
#include "ContextLossGLTest.moc"
