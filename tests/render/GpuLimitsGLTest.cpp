// The GL renderer at the edge of the GPU's limits. A volume beyond the 3D texture limit (capped
// here through RendererSettings::max3dTextureSize, since llvmpipe allows 2048) or beyond the
// volume budget is resampled on the CPU and shown over the same box: the frame equals the CPU
// reference of the resampled volume, and without a cap nothing changes. Refused allocations
// (volume texture, node buffer, frame targets; through the simulated limit, because llvmpipe
// reports GL_OUT_OF_MEMORY only for sizes it does not try, see realOutOfMemoryIsDetected) leave
// a working renderer that draws what fits, says what it lost, and recovers when memory allows.
#include <QOpenGLContext>
#include <QOpenGLFunctions_4_5_Core>
#include <QOpenGLVersionFunctionsFactory>
#include <QtTest>

#include "GlRenderHarness.h"
#include "SyntheticScenes.h"
#include "geometry/VolumeDownsampler.h"
#include "render/GpuMemoryCheck.h"

using namespace diaphane;
using diaphane::test::GlRenderHarness;

namespace {

constexpr glm::ivec2 kSize{80, 60};

Case withVolume(const Case& scene, std::shared_ptr<Volume> volume) {
  Case copy = scene;
  copy.volume = std::move(volume);
  return copy;
}

bool allPixelsAre(const std::vector<std::uint8_t>& rgba, std::array<std::uint8_t, 4> colour) {
  for (std::size_t i = 0; i < rgba.size(); i += 4) {
    if (!std::equal(colour.begin(), colour.end(), rgba.begin() + static_cast<std::ptrdiff_t>(i)))
      return false;
  }
  return true;
}

}  // namespace

class GpuLimitsGLTest : public QObject {
  Q_OBJECT

  std::unique_ptr<GlRenderHarness> harness_;
  // Scenes live as long as the harness: the renderer keeps a pointer to upload again.
  std::vector<std::unique_ptr<Case>> scenes_;

  const Case& keep(Case scene) {
    scenes_.push_back(std::make_unique<Case>(std::move(scene)));
    return *scenes_.back();
  }

  void expectMatches(const std::string& name, const test::GlFrame& frame,
                     const reference::ReferenceImage& expected) {
    bool passed = false;
    const auto difference =
        test::compareAndKeep(name, frame, expected.toRgba8TopDown(), passed, 2, 0.999);
    QVERIFY2(passed, (name + ": max " + std::to_string(difference.maxAbs)).c_str());
  }

 private slots:
  void initTestCase() {
    harness_ = std::make_unique<GlRenderHarness>();
    if (!harness_->isValid()) QSKIP(("no usable GL 4.5: " + harness_->error()).c_str());
  }

  // A test that failed half-way must not leave its limits on for the next one's upload.
  void init() {
    if (scenes_.empty()) return;
    (void)harness_->render(scenes_.back()->visualState, test::frontCamera(), {8, 8});
  }

  // 40^3 voxels under a cap of 24: resampled to 24^3 over the same box, and the frame is the CPU
  // reference of exactly that resampled volume (and bit-identical to uploading it directly).
  void aVolumeBeyondTheTextureLimitIsResampled() {
    const Case& scene = keep(test::nestedSpheres());
    harness_->setCase(scene);
    render::RendererSettings capped;
    capped.max3dTextureSize = 24;
    const test::GlFrame frame =
        harness_->render(scene.visualState, test::frontCamera(), kSize, capped);
    QCOMPARE(frame.statistics.glErrors, 0U);
    QVERIFY(frame.statistics.volumeResampled);
    QVERIFY(!frame.statistics.gpuMemoryFailure);
    const glm::ivec3 fitted =
        VolumeDownsampler::fittingDimensions(scene.volume->dimensions(), 24, 0);
    QCOMPARE(fitted, glm::ivec3(24));
    const Case& resampled = keep(withVolume(
        scene, std::make_shared<Volume>(VolumeDownsampler::downsample(*scene.volume, fitted))));
    harness_->setCase(resampled);
    expectMatches("resampled-volume", frame,
                  harness_->referenceAtGpuSampling(scene.visualState, test::frontCamera(), kSize));
    const test::GlFrame direct = harness_->render(scene.visualState, test::frontCamera(), kSize);
    QVERIFY(!direct.statistics.volumeResampled);
    QVERIFY2(direct.rgba == frame.rgba,
             "the capped upload differs from uploading the resampled volume");
    // And the resampling is visible: the full volume gives another image.
    harness_->setCase(scene);
    QVERIFY(harness_->render(scene.visualState, test::frontCamera(), kSize).rgba != frame.rgba);
  }

  // No cap, a cap at the GPU's limit and a cap the volume just fits: the same pixels, no warning.
  void aVolumeWithinTheLimitsIsUnchanged() {
    const Case& scene = keep(test::nestedSpheres());
    harness_->setCase(scene);
    const test::GlFrame plain = harness_->render(scene.visualState, test::frontCamera(), kSize);
    QVERIFY(!plain.statistics.volumeResampled);
    for (const int cap : {40, 4096}) {
      render::RendererSettings settings;
      settings.max3dTextureSize = cap;
      settings.volumeBudgetBytes = 40ULL * 40 * 40 * sizeof(float);
      const test::GlFrame frame =
          harness_->render(scene.visualState, test::frontCamera(), kSize, settings);
      QVERIFY(!frame.statistics.volumeResampled);
      QVERIFY2(frame.rgba == plain.rgba,
               qPrintable(QStringLiteral("cap %1 changed the image").arg(cap)));
    }
  }

  void aVolumeBeyondTheBudgetIsResampled() {
    const Case& scene = keep(test::nestedSpheres());
    harness_->setCase(scene);
    render::RendererSettings budgeted;
    budgeted.volumeBudgetBytes = 20ULL * 20 * 20 * sizeof(float);
    const test::GlFrame frame =
        harness_->render(scene.visualState, test::frontCamera(), kSize, budgeted);
    QCOMPARE(frame.statistics.glErrors, 0U);
    QVERIFY(frame.statistics.volumeResampled);
    QVERIFY(frame.statistics.textureBytes < 40ULL * 40 * 40 * sizeof(float));
    const glm::ivec3 fitted =
        VolumeDownsampler::fittingDimensions({40, 40, 40}, 2048, 20 * 20 * 20);
    QCOMPARE(fitted, glm::ivec3(20));
    const Case& resampled = keep(withVolume(
        scene, std::make_shared<Volume>(VolumeDownsampler::downsample(*scene.volume, fitted))));
    harness_->setCase(resampled);
    expectMatches("budget-volume", frame,
                  harness_->referenceAtGpuSampling(scene.visualState, test::frontCamera(), kSize));
  }

  // The GPU refuses the volume texture: the meshes are drawn without it, the failure is reported,
  // and with the memory back the volume returns.
  void aRefusedVolumeTextureLeavesTheMeshes() {
    const Case& scene = keep(test::nestedSpheres());
    harness_->setCase(scene);
    const test::GlFrame full = harness_->render(scene.visualState, test::frontCamera(), kSize);
    render::RendererSettings tight;
    tight.simulatedAllocationLimitBytes = 40ULL * 40 * 40 * sizeof(float) - 1;
    const test::GlFrame frame =
        harness_->render(scene.visualState, test::frontCamera(), kSize, tight);
    QCOMPARE(frame.statistics.glErrors, 0U);
    QVERIFY(frame.statistics.gpuMemoryFailure.has_value());
    QCOMPARE(frame.statistics.gpuMemoryFailure->resource, render::GpuResource::VolumeTexture);
    QCOMPARE(frame.statistics.gpuMemoryFailure->bytes, 40ULL * 40 * 40 * sizeof(float));
    QVERIFY(!frame.statistics.volumeMarched);
    const Case& meshesOnly = keep(withVolume(scene, nullptr));
    harness_->setCase(meshesOnly);
    expectMatches("refused-volume", frame,
                  harness_->referenceAtGpuSampling(scene.visualState, test::frontCamera(), kSize));
    harness_->setCase(scene);
    render::RendererSettings roomy;  // the limit changes: the case is uploaded again, and fits
    const test::GlFrame again =
        harness_->render(scene.visualState, test::frontCamera(), kSize, roomy);
    QVERIFY(!again.statistics.gpuMemoryFailure);
    QVERIFY2(again.rgba == full.rgba, "the volume did not come back");
  }

  // 16 translucent planes filling the view need 16 nodes a pixel (900 KiB at 80 x 60); refused
  // above 200 KiB, the node buffer shrinks until the GPU accepts it and the budget fallback
  // leaves planes out: exactly the image without them.
  void aRefusedNodeBufferFallsBackToFewerSegments() {
    const Case& scene = keep(test::planeStack(16, 0.3F));
    const Camera close = test::frontCamera(100.0);
    harness_->setCase(scene);
    render::RendererSettings tight;
    tight.simulatedAllocationLimitBytes = 200U << 10U;
    const test::GlFrame frame = harness_->render(scene.visualState, close, kSize, tight);
    QCOMPARE(frame.statistics.glErrors, 0U);
    QVERIFY(frame.statistics.gpuMemoryFailure.has_value());
    QCOMPARE(frame.statistics.gpuMemoryFailure->resource, render::GpuResource::NodeBuffer);
    QVERIFY(frame.statistics.fallbackActive);
    QVERIFY(!frame.statistics.omittedSegments.empty());
    QVERIFY(frame.statistics.nodeBytes <= tight.simulatedAllocationLimitBytes);
    VisualState hidden = scene.visualState;
    for (const std::size_t segment : frame.statistics.omittedSegments)
      hidden.segments[segment].visible = false;
    expectMatches("refused-nodes", frame, harness_->referenceAtGpuSampling(hidden, close, kSize));
    // Still usable: the next frame of the same scene renders the same way, without GL errors.
    const test::GlFrame next = harness_->render(scene.visualState, close, kSize, tight);
    QCOMPARE(next.statistics.glErrors, 0U);
    QVERIFY(next.rgba == frame.rgba);
    const test::GlFrame roomy = harness_->render(scene.visualState, close, kSize);
    QVERIFY(!roomy.statistics.fallbackActive);
    QVERIFY(!roomy.statistics.gpuMemoryFailure);
  }

  // Frame targets too large for the GPU: the frame is only cleared and says so; a size that fits
  // renders normally.
  void refusedFrameTargetsSkipTheFrame() {
    const Case& scene = keep(test::colouredPlanes(0.5F));
    harness_->setCase(scene);
    render::RendererSettings tight;
    tight.simulatedAllocationLimitBytes = 200U << 10U;  // 80 x 60 needs 113 KiB, 200 x 150 703 KiB
    const test::GlFrame skipped =
        harness_->render(scene.visualState, test::frontCamera(), {200, 150}, tight);
    QCOMPARE(skipped.statistics.glErrors, 0U);
    QVERIFY(skipped.statistics.frameSkipped);
    QVERIFY(skipped.statistics.gpuMemoryFailure.has_value());
    QCOMPARE(skipped.statistics.gpuMemoryFailure->resource, render::GpuResource::FrameTargets);
    QCOMPARE(skipped.statistics.gpuMemoryFailure->bytes, 24ULL * 200 * 150);
    QVERIFY(allPixelsAre(skipped.rgba, {0, 0, 0, 255}));
    const test::GlFrame fits =
        harness_->render(scene.visualState, test::frontCamera(), kSize, tight);
    QCOMPARE(fits.statistics.glErrors, 0U);
    QVERIFY(!fits.statistics.frameSkipped);
    expectMatches("after-refused-targets", fits,
                  harness_->referenceAtGpuSampling(scene.visualState, test::frontCamera(), kSize));
  }

  // llvmpipe refuses a 32 GiB 3D texture with a real GL_OUT_OF_MEMORY (it never allocates it):
  // the check the renderer uses after each allocation sees it, and a small one succeeds.
  void realOutOfMemoryIsDetected() {
    auto* gl = QOpenGLVersionFunctionsFactory::get<QOpenGLFunctions_4_5_Core>(
        QOpenGLContext::currentContext());
    QVERIFY(gl != nullptr);
    render::GpuMemoryCheck memory(*gl);
    GLint largest = 0;
    gl->glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &largest);
    GLuint texture = 0;
    gl->glCreateTextures(GL_TEXTURE_3D, 1, &texture);
    gl->glTextureStorage3D(texture, 1, GL_R32F, largest, largest, largest);
    const auto bytes = static_cast<std::uint64_t>(largest) * static_cast<std::uint64_t>(largest) *
                       static_cast<std::uint64_t>(largest) * 4U;
    const bool huge = memory.succeeded(render::GpuResource::VolumeTexture, bytes);
    gl->glDeleteTextures(1, &texture);
    if (huge) QSKIP("this GL accepted a texture of the largest size on every axis");
    QVERIFY(memory.latestFailure().has_value());
    QCOMPARE(memory.latestFailure()->bytes, bytes);
    QCOMPARE(memory.takeOtherErrors(), 0U);
    gl->glCreateTextures(GL_TEXTURE_3D, 1, &texture);
    gl->glTextureStorage3D(texture, 1, GL_R32F, 16, 16, 16);
    QVERIFY(memory.succeeded(render::GpuResource::VolumeTexture, 16 * 16 * 16 * 4));
    gl->glDeleteTextures(1, &texture);
  }
};

QTEST_MAIN(GpuLimitsGLTest)
#include "GpuLimitsGLTest.moc"
