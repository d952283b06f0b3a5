// The OpenXR session against the test double of a runtime, through the real Khronos loader, on
// the demo case:
// - the session starts on the current GLX context, begins when the runtime is ready, and each
//   eye the runtime receives equals byte for byte the mono frame of the hybrid renderer from
//   that eye's pose and field of view (HeadsetScene), the two eyes differing;
// - the session's own copies of the eyes (for the desktop mirror) are those images;
// - it ends through the runtime's life cycle, with no call the specification forbids;
// - a runtime without a headset is a clear error.
#include <QtTest>
#include <optional>

#include "DemoCase.h"
#include "GlRenderHarness.h"
#include "XrTestRuntime.h"
#include "model/HeadsetScene.h"
#include "render/OffscreenFramebuffer.h"
#include "xr/OpenXrSession.h"
#include "xr/XrFailure.h"

using namespace diaphane;

namespace {

constexpr int kMostFramesToStart = 10;

}  // namespace

class OpenXrSessionGLTest : public QObject {
  Q_OBJECT

  std::unique_ptr<test::GlRenderHarness> harness_;
  Case demo_;
  TestXrRuntimeControl* runtime_ = nullptr;
  Camera desktop_;

  // Renders each eye as the workstation does: the case placed in front of the first head pose.
  struct EyeRendering {
    std::optional<HeadsetScene> scene;
    std::array<EyeView, 2> views{};
  };
  xr::OpenXrSession::EyeRenderer rendererFor(EyeRendering& rendering) {
    return [this, &rendering](const xr::HeadsetFrame& frame, int eye, GLuint framebuffer,
                              glm::ivec2 size) {
      if (!rendering.scene) rendering.scene = HeadsetScene::placeInFront(desktop_, frame.head);
      const auto index = static_cast<std::size_t>(eye);
      rendering.views[index] =
          rendering.scene->eye(frame.eyes[index], frame.fovs[index], demo_.sceneBounds());
      harness_->renderInto(demo_.visualState, rendering.views[index].view,
                           rendering.views[index].projection, framebuffer, size);
    };
  }

 private slots:
  void initTestCase() {
    harness_ = std::make_unique<test::GlRenderHarness>();
    if (!harness_->isValid()) QSKIP(harness_->error().c_str());
    demo_ = test::openDemoCase();
    harness_->setCase(demo_);
    desktop_ = *Camera::named("anterior", demo_.sceneBounds(), 1.2);
    QString error;
    runtime_ = test::selectTestXrRuntime(error);
    QVERIFY2(runtime_ != nullptr, qPrintable(error));
  }

  void eachEyeIsTheMonoFrameOfItsPose() {
    runtime_->reset();
    xr::OpenXrSession session(harness_->gl());
    QCOMPARE(QString::fromStdString(session.runtimeName()),
             QStringLiteral("Diaphane test runtime (test double) 0.1.0"));
    QCOMPARE(QString::fromStdString(runtime_->applicationName), QStringLiteral("Diaphane"));
    EyeRendering rendering;
    int frames = 0;
    while (frames < kMostFramesToStart && !session.frame(rendererFor(rendering))) ++frames;
    QVERIFY2(frames < kMostFramesToStart, "the session never rendered a frame");
    QVERIFY(session.running());
    QCOMPARE(runtime_->framesSubmitted, 1);
    QCOMPARE(runtime_->lastViews.size(), std::size_t{2});
    const glm::ivec2 size(static_cast<int>(runtime_->eyeWidth),
                          static_cast<int>(runtime_->eyeHeight));
    for (std::size_t eye = 0; eye < 2; ++eye) {
      const TestXrSubmittedView& submitted = runtime_->lastViews[eye];
      QCOMPARE(submitted.width, size.x);
      QCOMPARE(submitted.height, size.y);
      // The projection view is the pose and field of view the runtime gave for that eye.
      const float side = eye == 0 ? -0.5F : 0.5F;
      QCOMPARE(submitted.pose.position.x, side * runtime_->eyeSeparationMetres);
      QCOMPARE(submitted.fov.angleLeft, runtime_->fov[eye].angleLeft);
      const test::GlFrame mono = harness_->render(demo_.visualState, rendering.views[eye].view,
                                                  rendering.views[eye].projection, size);
      QCOMPARE(mono.statistics.glErrors, 0U);
      QVERIFY2(submitted.rgbaTopDown == mono.rgba,
               "the headset's eye differs from the mono frame of that eye");
      QVERIFY2(session.eyeFrame(static_cast<int>(eye))->readRgba8TopDown() == mono.rgba,
               "the mirror's copy differs from the eye submitted");
    }
    QVERIFY(runtime_->lastViews[0].rgbaTopDown != runtime_->lastViews[1].rgbaTopDown);
    // The case is in view: the frame is not all background.
    const auto& left = runtime_->lastViews[0].rgbaTopDown;
    QVERIFY(std::any_of(left.begin(), left.end(), [](std::uint8_t value) { return value > 40; }));

    session.requestEnd();
    for (int i = 0; i < kMostFramesToStart && !session.ended(); ++i)
      session.frame(rendererFor(rendering));
    QVERIFY(session.ended());
    QVERIFY(!session.running());
    QVERIFY2(runtime_->violations.empty(),
             runtime_->violations.empty() ? "" : runtime_->violations.front().c_str());
  }

  void theHeadMovesTheEyes() {
    runtime_->reset();
    xr::OpenXrSession session(harness_->gl());
    EyeRendering rendering;
    for (int i = 0; i < kMostFramesToStart && !session.frame(rendererFor(rendering)); ++i) {}
    const std::vector<std::uint8_t> before = runtime_->lastViews.at(0).rgbaTopDown;
    // A step of 5 cm to the left: the case stays where it was placed, the eyes see it move.
    runtime_->head.position.x -= 0.05F;
    QVERIFY(session.frame(rendererFor(rendering)));
    QCOMPARE(runtime_->framesSubmitted, 2);
    QCOMPARE(session.lastFrame().head.positionMetres.x, static_cast<double>(-0.05F));
    QVERIFY(runtime_->lastViews.at(0).rgbaTopDown != before);
    const HeadsetPose head = session.lastFrame().head;
    const Camera followed = rendering.scene->headCamera(head, desktop_.viewAngleDegrees);
    const Camera start = rendering.scene->headCamera(
        HeadsetPose{{1.0, 0.0, 0.0, 0.0}, {0.0, 1.6, 0.0}}, desktop_.viewAngleDegrees);
    QVERIFY(std::abs(glm::distance(followed.position, start.position) - 50.0) < 1e-3);
    QVERIFY(runtime_->violations.empty());
  }

  // A frame whose eye fails is still ended, so the runtime is not left waiting for it, and the
  // next frame goes on.
  void aFailingEyeStillEndsItsFrame() {
    runtime_->reset();
    xr::OpenXrSession session(harness_->gl());
    EyeRendering rendering;
    for (int i = 0; i < kMostFramesToStart && !session.frame(rendererFor(rendering)); ++i) {}
    QCOMPARE(runtime_->framesSubmitted, 1);
    const auto failing = [](const xr::HeadsetFrame&, int, GLuint, glm::ivec2) {
      throw std::runtime_error("eye failed");
    };
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, session.frame(failing));
    QVERIFY(session.frame(rendererFor(rendering)));
    QCOMPARE(runtime_->framesSubmitted, 2);
    QVERIFY2(runtime_->violations.empty(),
             runtime_->violations.empty() ? "" : runtime_->violations.front().c_str());
  }

  void aRuntimeWithoutAHeadsetIsAClearError() {
    runtime_->reset();
    runtime_->noHeadset = true;
    try {
      xr::OpenXrSession session(harness_->gl());
      QFAIL("a session started without a headset");
    } catch (const xr::XrFailure& failure) {
      QVERIFY2(
          QString::fromUtf8(failure.what()).contains(QStringLiteral("no headset is connected")),
          failure.what());
    }
    QVERIFY(runtime_->violations.empty());
  }
};

QTEST_MAIN(OpenXrSessionGLTest)
#include "OpenXrSessionGLTest.moc"
