// Meshes drawn at their coarser levels (RendererSettings::meshDetailPixels): off, the frame is
// the one of a case without levels, bit for bit; on, the renderer draws fewer triangles the
// farther the meshes are and the more pixels it may move them, the silhouettes move by less
// than the pixels allowed, and the colour changes (the coarser triangles' shading) stay at
// their measured place on the error axis.
#include <QtTest>
#include <algorithm>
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

  // The spheres' levels are 0.02, 0.10 and 0.33 mm from their full meshes; from 150 mm half a
  // pixel is about 0.25 mm (the second level), from 1200 mm or at 4 pixels the coarsest.
  void fartherAndLooserDrawsFewerTriangles() {
    Case scene = threeSpheres();
    MeshLevels::buildFor(scene, 2);
    const std::uint64_t full = fullTriangles(scene);
    const std::uint64_t near = render(scene, 0.5, 150.0).statistics.trianglesDrawn;
    const std::uint64_t far = render(scene, 0.5, 1200.0).statistics.trianglesDrawn;
    const std::uint64_t loose = render(scene, 4.0, 150.0).statistics.trianglesDrawn;
    QVERIFY2(near < full, qPrintable(QString("%1 of %2").arg(near).arg(full)));
    QVERIFY2(far < near, qPrintable(QString("%1 against %2").arg(far).arg(near)));
    QVERIFY2(loose < near, qPrintable(QString("%1 against %2").arg(loose).arg(near)));
  }

  // Half a pixel of surface moves each silhouette by at most half a pixel: a pixel covered in
  // one frame and not in the other lies on the full frame's silhouette (a neighbour of it is
  // on the other side). The colours change over the whole of a coarser surface, where its
  // larger triangles interpolate the normals differently.
  void halfAPixelMovesTheSilhouettesLessThanAPixel() {
    Case scene = threeSpheres();
    MeshLevels::buildFor(scene, 2);
    const Frame full = render(scene, 0.0, 300.0);
    const Frame coarse = render(scene, 0.5, 300.0);
    QVERIFY(coarse.statistics.segmentsCoarser > 0);
    const auto covered = [](const Frame& frame, int x, int y) {
      const std::size_t at =
          4 * (static_cast<std::size_t>(y) * kSize.x + static_cast<std::size_t>(x));
      return !std::equal(frame.rgba.begin() + static_cast<std::ptrdiff_t>(at),
                         frame.rgba.begin() + static_cast<std::ptrdiff_t>(at + 4),
                         frame.rgba.begin());  // the corner is background
    };
    int moved = 0;
    for (int y = 1; y + 1 < kSize.y; ++y) {
      for (int x = 1; x + 1 < kSize.x; ++x) {
        const bool inFull = covered(full, x, y);
        if (inFull == covered(coarse, x, y)) continue;
        ++moved;
        bool onSilhouette = false;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) onSilhouette |= covered(full, x + dx, y + dy) != inFull;
        QVERIFY2(onSilhouette,
                 qPrintable(QString("pixel %1, %2 moved off the silhouette").arg(x).arg(y)));
      }
    }
    const reference::ImageDifference difference =
        reference::ImageDifference::between(coarse.rgba, full.rgba);
    qInfo("%d pixels changed coverage; colours: %s", moved, difference.summary().c_str());
    // Measured: the coarsest levels (320 triangles a sphere), RMSE 1.26, max 70, 94.6 % of
    // pixels within 1 LSB.
    QVERIFY2(difference.rmse < 2.0, difference.summary().c_str());
    QVERIFY2(difference.fractionPixelsWithin1 > 0.9, difference.summary().c_str());
  }
};

QTEST_MAIN(MeshLevelGLTest)
#include "MeshLevelGLTest.moc"
