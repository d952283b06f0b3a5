// Empty-space skipping (RendererSettings::skipEmptyBricks): the GL image with bricks stepped
// over is bit-identical to marching every step, on a synthetic scene built to exercise it (blobs
// in air, a structure one voxel thin, meshes inside skipped space and across it) and on the demo
// case, over the settings and cameras that change how steps fall (jitter, step, early stop,
// gradient shading, a camera inside the volume, a ROI, no brick contributing at all, which the
// occupied box answers), after a classification change and after a new case. Each check also
// proves that bricks were in fact skipped (the sampled share < 1).
#include <QtTest>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "GlRenderHarness.h"
#include "SyntheticScenes.h"
#include "TestData.h"
#include "io/CaseLoader.h"
#include "reference/Compositing.h"

using namespace diaphane;
using diaphane::test::GlRenderHarness;

namespace {

constexpr glm::ivec2 kSize{96, 72};

// Air with two dense blobs, one plane one voxel thin, 1 mm voxels, centred on the origin.
std::shared_ptr<Volume> blobVolume() {
  return test::centredVolume({64, 48, 64}, 1.0, [](glm::ivec3 i) {
    const glm::dvec3 p = glm::dvec3(i) - glm::dvec3(31.5, 23.5, 31.5);
    if (glm::length(p - glm::dvec3(-12.0, 0.0, -10.0)) < 8.0) return 320;
    if (glm::length(p - glm::dvec3(14.0, 6.0, 12.0)) < 5.0) return 650;
    if (i.x == 52 && i.z > 8 && i.z < 40) return 400;
    return -1000;
  });
}

// Transparent below 200 HU: everything but the blobs and the plane is empty space.
void useBlobTransferFunction(VisualState& state) {
  state.windowing = {0.0, 2000.0};
  state.transferFunction.enabled = true;
  state.transferFunction.unitDistanceMm = 1.0;
  state.transferFunction.points = {{200.0, {0.9F, 0.5F, 0.3F, 0.0F}},
                                   {300.0, {0.9F, 0.6F, 0.3F, 0.25F}},
                                   {700.0, {1.0F, 1.0F, 0.9F, 0.7F}}};
}

Case blobScene() {
  Case scene;
  scene.name = "blobs";
  scene.volume = blobVolume();
  test::addSegment(scene, "in empty space", test::sphereMesh({10.0, -10.0, -14.0}, 6.0, 2),
                   {0.2F, 0.8F, 0.3F}, 0.4F);
  test::addSegment(scene, "across a blob",
                   test::boxMesh({-12.0, 0.0, -10.0}, {4.0, 12.0, 3.0}, 20.0), {0.3F, 0.4F, 0.9F},
                   0.5F);
  // A shell in the empty bricks around the first blob: its fragments lie just before the
  // bricks where the march must sample again.
  test::addSegment(scene, "shell around a blob", test::sphereMesh({-12.0, 0.0, -10.0}, 14.0, 3),
                   {0.8F, 0.3F, 0.8F}, 0.3F);
  test::addSegment(scene, "plane",
                   test::quadMesh({0.0, 8.0, 5.0}, {18.0, 0.0, 0.0}, {0.0, 0.0, 9.0}),
                   {0.9F, 0.9F, 0.2F}, 0.3F);
  scene.syncAppearances();
  useBlobTransferFunction(scene.visualState);
  return scene;
}

Camera obliqueCamera(double distance) {
  Camera camera = test::frontCamera(distance);
  camera.position = distance * glm::normalize(glm::dvec3(0.45, -1.0, 0.3));
  return camera;
}

}  // namespace

class EmptySpaceSkippingGLTest : public QObject {
  Q_OBJECT

  std::unique_ptr<GlRenderHarness> harness_;

  // Renders with and without skipping; the two must agree in every byte, and skipping must
  // have left out part of the volume.
  void expectIdentical(const std::string& name, const VisualState& state, const Camera& camera,
                       glm::ivec2 size, render::RendererSettings settings) {
    settings.skipEmptyBricks = false;
    const test::GlFrame every = harness_->render(state, camera, size, settings);
    settings.skipEmptyBricks = true;
    const test::GlFrame skipping = harness_->render(state, camera, size, settings);
    QCOMPARE(every.statistics.glErrors, 0U);
    QCOMPARE(skipping.statistics.glErrors, 0U);
    QCOMPARE(every.statistics.sampledBrickFraction, 1.0);
    QVERIFY2(
        skipping.statistics.sampledBrickFraction < 1.0,
        qPrintable(QString::fromStdString(name) + ": no brick was empty, so nothing was tested"));
    bool passed = true;
    const auto difference =
        test::compareAndKeep(name + "-skip", skipping, every.rgba, passed, 0, 1.0);
    QVERIFY2(skipping.rgba == every.rgba,
             qPrintable(QString::fromStdString(
                 name + ": skipping changed the image: " + difference.summary())));
    // Not only background: the scene shows.
    std::size_t shown = 0;
    for (std::size_t i = 0; i < every.rgba.size(); i += 4) {
      for (std::size_t channel = 0; channel < 3; ++channel) {
        const int background =
            reference::Compositing::toByte(state.background[static_cast<int>(channel)]);
        if (std::abs(int{every.rgba[i + channel]} - background) > 8) {
          ++shown;
          break;
        }
      }
    }
    QVERIFY2(shown > every.rgba.size() / 4 / 50,
             qPrintable(QString::fromStdString(name) + ": almost nothing shows"));
  }

 private slots:
  void initTestCase() {
    harness_ = std::make_unique<GlRenderHarness>();
    if (!harness_->isValid()) QSKIP(("no usable GL 4.5: " + harness_->error()).c_str());
  }

  void syntheticSceneIsBitIdentical_data() {
    QTest::addColumn<QString>("variant");
    for (const char* variant :
         {"hybrid", "no jitter, no early stop", "gradient shading", "volume only", "oblique",
          "camera inside the volume", "coarse step", "step of a brick", "fine step",
          "rotated roi sphere", "other jitter seed", "pre-integrated",
          "pre-integrated, gradient shading", "pre-integrated, oblique",
          "pre-integrated, step of a brick", "pre-integrated, fine step",
          "pre-integrated, visible only between", "no brick contributes",
          "pre-integrated, no brick contributes"}) {
      QTest::newRow(variant) << QString(variant);
    }
  }
  void syntheticSceneIsBitIdentical() {
    QFETCH(QString, variant);
    const Case scene = blobScene();
    harness_->setCase(scene);
    VisualState state = scene.visualState;
    Camera camera = test::frontCamera(160.0);
    render::RendererSettings settings;
    settings.preintegrated = variant.startsWith("pre-integrated");
    if (settings.preintegrated) variant = variant.mid(16);  // the rest names the variant
    if (variant == "no jitter, no early stop") {
      settings.jitter = false;
      settings.earlyStop = false;
    } else if (variant == "gradient shading") {
      state.gradientShading = true;
    } else if (variant == "volume only") {
      state.renderMode = RenderMode::VolumeOnly;
    } else if (variant == "oblique") {
      camera = obliqueCamera(150.0);
    } else if (variant == "camera inside the volume") {
      camera = obliqueCamera(12.0);
    } else if (variant == "coarse step") {
      settings.stepMm = 2.3;
    } else if (variant == "step of a brick") {
      settings.stepMm = 7.3;  // the step after a jump may reach visible voxels
    } else if (variant == "fine step") {
      settings.stepMm = 0.17;
    } else if (variant == "rotated roi sphere") {
      state.roi.enabled = true;
      state.roi.shape = RoiShape::Sphere;
      state.roi.center = {-4.0, 0.0, 0.0};
      state.roi.halfSize = {26.0, 20.0, 24.0};
      state.roi.rotationDegrees = {10.0, 0.0, 25.0};
    } else if (variant == "other jitter seed") {
      settings.jitterSeed = 977;
    } else if (variant == "no brick contributes") {
      // Marched all the same: the occupied box is empty, and the meshes are all that shows.
      settings.skipTransparentVolume = false;
      for (TransferFunctionPoint& point : state.transferFunction.points) point.rgba.a = 0.0F;
    } else if (variant == "visible only between") {
      // Air and the blobs are transparent, HU between them visible: a piece from an air sample
      // to a blob sample crosses the visible range, which only pre-integration shows.
      state.transferFunction.points = {{-700.0, {0.3F, 0.8F, 0.9F, 0.0F}},
                                       {-500.0, {0.3F, 0.8F, 0.9F, 0.6F}},
                                       {-300.0, {0.3F, 0.8F, 0.9F, 0.0F}}};
    }
    const std::string prefix = settings.preintegrated ? "blobs-preintegrated-" : "blobs-";
    expectIdentical(prefix + variant.toStdString(), state, camera, kSize, settings);
  }

  // A new table reclassifies the bricks: a wider opaque range samples more of them, and the
  // image still equals marching every step.
  void aClassificationChangeReclassifiesTheBricks() {
    const Case scene = blobScene();
    harness_->setCase(scene);
    VisualState state = scene.visualState;
    const double narrow =
        harness_->render(state, test::frontCamera(160.0), kSize).statistics.sampledBrickFraction;
    state.transferFunction.points.front().hu = -1100.0;  // now air is faintly visible too
    state.transferFunction.points.front().rgba.a = 0.002F;
    const double wide =
        harness_->render(state, test::frontCamera(160.0), kSize).statistics.sampledBrickFraction;
    QVERIFY2(narrow < 0.5, qPrintable(QString("blob table samples %1 of the bricks").arg(narrow)));
    QCOMPARE(wide, 1.0);
    useBlobTransferFunction(state);
    state.transferFunction.points[1].hu = 500.0;  // only the denser blob and nothing else
    expectIdentical("blobs-reclassified", state, test::frontCamera(160.0), kSize, {});
  }

  // A new case brings its own bricks.
  void aNewCaseBringsItsOwnBricks() {
    const Case first = blobScene();
    harness_->setCase(first);
    (void)harness_->render(first.visualState, test::frontCamera(160.0), kSize);
    Case second = test::nestedSpheres();
    useBlobTransferFunction(second.visualState);
    second.visualState.transferFunction.points = {{250.0, {1.0F, 0.7F, 0.4F, 0.0F}},
                                                  {400.0, {1.0F, 0.7F, 0.4F, 0.3F}}};
    harness_->setCase(second);
    expectIdentical("nested-after-blobs", second.visualState, test::frontCamera(), kSize, {});
  }

  void demoCaseIsBitIdentical_data() {
    QTest::addColumn<QString>("table");
    QTest::addColumn<bool>("oblique");
    QTest::addColumn<bool>("preintegrated");
    QTest::newRow("bone, anterior") << QString("bone") << false << false;
    QTest::newRow("bone, oblique") << QString("bone") << true << false;
    QTest::newRow("window as loaded, oblique") << QString("as loaded") << true << false;
    QTest::newRow("bone, oblique, pre-integrated") << QString("bone") << true << true;
    QTest::newRow("window as loaded, pre-integrated") << QString("as loaded") << false << true;
  }
  void demoCaseIsBitIdentical() {
    QFETCH(QString, table);
    QFETCH(bool, oblique);
    QFETCH(bool, preintegrated);
    Diagnostics diagnostics;
    Case demo = CaseLoader::open({test::repoPath("data/demo/demo.diaphane.json")}, diagnostics);
    if (!demo.volume) QSKIP("the demo case did not load");
    demo.syncAppearances();
    harness_->setCase(demo);
    VisualState state = demo.visualState;
    if (table == "bone") {
      state.windowing = {400.0, 1800.0};
      state.transferFunction.enabled = true;
      state.transferFunction.points = {{150.0, {0.9F, 0.8F, 0.6F, 0.0F}},
                                       {400.0, {1.0F, 0.9F, 0.8F, 0.3F}},
                                       {1200.0, {1.0F, 1.0F, 1.0F, 0.8F}}};
    }
    const glm::ivec2 size{160, 90};
    Camera camera =
        *Camera::named("anterior", demo.sceneBounds(), static_cast<double>(size.x) / size.y);
    if (oblique) {
      const double distance = glm::length(camera.position - camera.focalPoint);
      camera.position = camera.focalPoint + distance * glm::normalize(glm::dvec3(0.5, -1.0, 0.35));
    }
    render::RendererSettings settings;
    settings.preintegrated = preintegrated;
    expectIdentical("demo-" + table.toStdString() + (oblique ? "-oblique" : "") +
                        (preintegrated ? "-preintegrated" : ""),
                    state, camera, size, settings);
  }
};

QTEST_MAIN(EmptySpaceSkippingGLTest)
#include "EmptySpaceSkippingGLTest.moc"
