// Meshes drawn at their coarser levels (RendererSettings::meshDetailPixels): off, the frame is
// the one of a case without levels, bit for bit; on, the renderer draws fewer triangles the
// farther the meshes are and the more pixels it may move them, and the image stays within the
// pixels allowed of the full meshes' (the difference is at the silhouettes only).
#include <QtTest>
#include <vector>

#include "SyntheticScenes.h"
#include "TestGlContext.h"
#include "geometry/MeshLevels.h"
#include "reference/ImageDifference.h"
#include "render/HybridRenderer.h"
#include "render/OffscreenFramebuffer.h"
#include "render/OffscreenGlContext.h"

using namespace diaphane;

namespace {

constexpr glm::ivec2 kSize{160, 120};

struct Frame {
  std::vector<std::uint8_t> rgba;
  render::FrameStatistics statistics;
};

// Three translucent spheres fine enough (20 480 triangles each) to have levels.
Case threeSpheres() {
  Case scene;
  scene.name = "three spheres";
  test::addSegment(scene, "left", test::sphereMesh({-45.0, 0.0, 0.0}, 20.0, 5), {0.9F, 0.3F, 0.2F},
                   0.5F);
  test::addSegment(scene, "middle", test::sphereMesh({0.0, 10.0, 0.0}, 25.0, 5), {0.2F, 0.8F, 0.3F},
                   0.5F);
  test::addSegment(scene, "right", test::sphereMesh({45.0, 0.0, 0.0}, 20.0, 5), {0.2F, 0.4F, 0.9F},
                   0.5F);
  scene.syncAppearances();
  scene.visualState.renderMode = RenderMode::MeshesOnly;
  return scene;
}

std::uint64_t fullTriangles(const Case& scene) {
  std::uint64_t triangles = 0;
  for (const Segment& segment : scene.segments) triangles += segment.mesh->triangleCount();
  return triangles;
}

}  // namespace

class MeshLevelGLTest : public QObject {
  Q_OBJECT

  std::unique_ptr<render::OffscreenGlContext> context_;
  QOpenGLFunctions_4_5_Core* gl_ = nullptr;

  Frame render(const Case& scene, double detailPixels, double cameraDistance) {
    render::RendererSettings settings;
    settings.meshDetailPixels = detailPixels;
    render::HybridRenderer renderer;
    renderer.setSettings(settings);
    renderer.setCase(scene);
    const Camera camera = test::frontCamera(cameraDistance);
    render::OffscreenFramebuffer target(*gl_, kSize);
    renderer.render(scene.visualState, camera.view(),
                    camera.projection(static_cast<double>(kSize.x) / kSize.y, scene.sceneBounds()),
                    target.id(), kSize);
    return {target.readRgba8TopDown(), renderer.statistics()};
  }

 private slots:
  void initTestCase() {
    const std::string missing = test::openTestGlContext(context_, gl_);
    if (!missing.empty()) QSKIP(missing.c_str());
  }

  void withoutDetailTheLevelsAreNeverDrawn() {
    const Case plain = threeSpheres();
    Case withLevels = plain;
    MeshLevels::buildFor(withLevels, 2);
    for (const Segment& segment : withLevels.segments) QVERIFY(!segment.levels.empty());
    const Frame expected = render(plain, 0.0, 300.0);
    const Frame actual = render(withLevels, 0.0, 300.0);
    QVERIFY(actual.rgba == expected.rgba);
    QCOMPARE(actual.statistics.trianglesDrawn, fullTriangles(plain));
    QCOMPARE(actual.statistics.segmentsCoarser, std::size_t{0});
    // A case without levels ignores the setting.
    const Frame noLevels = render(plain, 2.0, 300.0);
    QVERIFY(noLevels.rgba == expected.rgba);
  }

  void fartherAndLooserDrawsFewerTriangles() {
    Case scene = threeSpheres();
    MeshLevels::buildFor(scene, 2);
    const std::uint64_t full = fullTriangles(scene);
    const std::uint64_t near = render(scene, 0.5, 300.0).statistics.trianglesDrawn;
    const std::uint64_t far = render(scene, 0.5, 1200.0).statistics.trianglesDrawn;
    const std::uint64_t loose = render(scene, 4.0, 300.0).statistics.trianglesDrawn;
    QVERIFY2(near < full, qPrintable(QString("%1 of %2").arg(near).arg(full)));
    QVERIFY2(far < near, qPrintable(QString("%1 against %2").arg(far).arg(near)));
    QVERIFY2(loose < near, qPrintable(QString("%1 against %2").arg(loose).arg(near)));
  }

  // Half a pixel of surface moves the silhouettes by at most half a pixel: the colour changes
  // are confined to the few pixels along them.
  void halfAPixelChangesOnlyTheSilhouettes() {
    Case scene = threeSpheres();
    MeshLevels::buildFor(scene, 2);
    const Frame full = render(scene, 0.0, 300.0);
    const Frame coarse = render(scene, 0.5, 300.0);
    QVERIFY(coarse.statistics.segmentsCoarser > 0);
    const reference::ImageDifference difference =
        reference::ImageDifference::between(coarse.rgba, full.rgba);
    // Measured: RMSE 0.26, max 6, 98.2 % of pixels within 1 LSB; the coarsest levels (960
    // triangles) give RMSE 1.26, max 70, 94.6 %.
    QVERIFY2(difference.rmse < 0.6, difference.summary().c_str());
    QVERIFY2(difference.maxAbs <= 32, difference.summary().c_str());
    QVERIFY2(difference.fractionPixelsWithin1 > 0.97, difference.summary().c_str());
  }
};

QTEST_MAIN(MeshLevelGLTest)
#include "MeshLevelGLTest.moc"
