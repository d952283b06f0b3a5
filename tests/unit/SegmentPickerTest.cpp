// Picking in the 3D view: the nearest drawn surface under a pixel, and where it is. Two boxes one
// behind the other, seen from the front: the front one is picked where it covers the back one,
// hiding it (or making it fully transparent, or switching to a mode without meshes) picks what
// is behind, the ROI's mesh clipping removes what it cuts away, and empty pixels pick nothing.
#include <QtTest>

#include "SyntheticScenes.h"
#include "reference/SegmentPicker.h"

using namespace diaphane;
using diaphane::reference::SegmentPicker;

namespace {

constexpr glm::ivec2 kViewport{200, 200};

Case twoBoxes() {
  Case scene;
  // The camera looks along +y: the front box (y = -20..-10) hides the middle of the back one.
  scene.segments.reserve(2);
  test::addSegment(scene, "front", test::boxMesh({0.0, -15.0, 0.0}, {10.0, 5.0, 10.0}, 0.0),
                   {1.0F, 0.0F, 0.0F}, 0.5F);
  test::addSegment(scene, "back", test::boxMesh({0.0, 20.0, 0.0}, {30.0, 5.0, 30.0}, 0.0),
                   {0.0F, 0.0F, 1.0F}, 1.0F);
  return scene;
}

glm::dmat4 viewProjection(const Case& scene) {
  const Camera camera = test::frontCamera();
  return camera.projection(1.0, scene.sceneBounds()) * camera.view();
}

}  // namespace

class SegmentPickerTest : public QObject {
  Q_OBJECT
 private slots:
  void picksTheNearestDrawnSurface() {
    const Case scene = twoBoxes();
    const SegmentPicker picker(scene);
    const glm::dmat4 matrix = viewProjection(scene);
    const glm::dvec2 centre{100.0, 100.0};
    const auto front = picker.pick(scene.visualState, centre, kViewport, matrix);
    QVERIFY(front.has_value());
    QCOMPARE(front->segment, std::size_t{0});
    // The ray through the centre meets the front face of the front box at y = -20.
    QVERIFY(std::abs(front->point.y + 20.0) < 1e-6);
    QVERIFY(std::abs(front->point.x) < 1.0 && std::abs(front->point.z) < 1.0);

    VisualState hidden = scene.visualState;
    hidden.segments[0].visible = false;
    const auto back = picker.pick(hidden, centre, kViewport, matrix);
    QVERIFY(back.has_value());
    QCOMPARE(back->segment, std::size_t{1});
    QVERIFY(std::abs(back->point.y - 15.0) < 1e-6);

    VisualState transparent = scene.visualState;
    transparent.segments[0].opacity = 0.0F;
    QCOMPARE(picker.pick(transparent, centre, kViewport, matrix)->segment, std::size_t{1});
  }

  void picksNothingWhereNothingIsDrawn() {
    const Case scene = twoBoxes();
    const SegmentPicker picker(scene);
    const glm::dmat4 matrix = viewProjection(scene);
    QVERIFY(!picker.pick(scene.visualState, {2.0, 2.0}, kViewport, matrix).has_value());
    VisualState volumeOnly = scene.visualState;
    volumeOnly.renderMode = RenderMode::VolumeOnly;
    QVERIFY(!picker.pick(volumeOnly, {100.0, 100.0}, kViewport, matrix).has_value());
  }

  void theRoiClipsWhatItCutsAway() {
    const Case scene = twoBoxes();
    const SegmentPicker picker(scene);
    VisualState clipped = scene.visualState;
    clipped.roi.enabled = true;
    clipped.roi.clipMeshes = true;
    clipped.roi.center = {0.0, 20.0, 0.0};
    clipped.roi.halfSize = {40.0, 10.0, 40.0};
    const auto pick = picker.pick(clipped, {100.0, 100.0}, kViewport, viewProjection(scene));
    QVERIFY(pick.has_value());
    QCOMPARE(pick->segment, std::size_t{1});
    // Without mesh clipping the ROI changes nothing.
    clipped.roi.clipMeshes = false;
    QCOMPARE(picker.pick(clipped, {100.0, 100.0}, kViewport, viewProjection(scene))->segment,
             std::size_t{0});
  }
};

QTEST_APPLESS_MAIN(SegmentPickerTest)
#include "SegmentPickerTest.moc"
