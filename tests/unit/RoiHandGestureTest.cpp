// RoiHandGesture: one grabbing hand moves the ROI by its own motion (in patient millimetres,
// through the case's placement in the room), two hands scale it by their distance, a hand
// joining or leaving re-anchors without a jump, a disabled ROI is enabled, sizes are clamped,
// and nothing happens without a grab or with an untracked hand.
#include <QtTest>

#include "model/RoiHandGesture.h"

using namespace diaphane;

namespace {

HeadsetScene placed() {
  Camera desktop;
  desktop.position = {0.0, -500.0, 0.0};
  desktop.focalPoint = {0.0, 0.0, 0.0};
  desktop.viewUp = {0.0, 0.0, 1.0};
  HeadsetPose head;
  head.positionMetres = {0.0, 1.6, 0.0};
  return HeadsetScene::placeInFront(desktop, head);
}

HeadsetHand grabbingAt(glm::dvec3 metres) {
  HeadsetHand hand;
  hand.tracked = true;
  hand.grab = true;
  hand.grip.positionMetres = metres;
  return hand;
}

RegionOfInterest box() {
  RegionOfInterest roi;
  roi.enabled = true;
  roi.center = {10.0, 20.0, 30.0};
  roi.halfSize = {40.0, 30.0, 20.0};
  return roi;
}

bool near(const glm::dvec3& a, const glm::dvec3& b) { return glm::distance(a, b) < 1e-9; }

}  // namespace

class RoiHandGestureTest : public QObject {
  Q_OBJECT
 private slots:
  void oneHandMovesTheRoiByItsMotion() {
    const HeadsetScene scene = placed();
    RoiHandGesture gesture;
    const glm::dvec3 start(0.1, 1.4, -0.4);
    const auto first = gesture.update(scene, {grabbingAt(start), HeadsetHand{}}, box());
    QVERIFY(first && near(first->center, box().center));
    QVERIFY(gesture.active());
    // 5 cm to the room's right: the desktop camera's right, patient +x here (looking along +y).
    const auto moved = gesture.update(
        scene, {grabbingAt(start + glm::dvec3(0.05, 0.0, 0.0)), HeadsetHand{}}, box());
    QVERIFY(moved.has_value());
    QVERIFY(near(moved->center, box().center + glm::dvec3(50.0, 0.0, 0.0)));
    QVERIFY(near(moved->halfSize, box().halfSize));
    // 2 cm up in the room: the desktop's up, patient +z.
    const auto raised = gesture.update(
        scene, {grabbingAt(start + glm::dvec3(0.05, 0.02, 0.0)), HeadsetHand{}}, box());
    QVERIFY(near(raised->center, box().center + glm::dvec3(50.0, 0.0, 20.0)));
  }

  void twoHandsScaleItByTheirDistance() {
    const HeadsetScene scene = placed();
    RoiHandGesture gesture;
    const glm::dvec3 left(-0.1, 1.4, -0.4);
    const glm::dvec3 right(0.1, 1.4, -0.4);
    const auto first = gesture.update(scene, {grabbingAt(left), grabbingAt(right)}, box());
    QVERIFY(first && near(first->halfSize, box().halfSize));
    const auto wider = gesture.update(
        scene,
        {grabbingAt(left - glm::dvec3(0.05, 0, 0)), grabbingAt(right + glm::dvec3(0.05, 0, 0))},
        box());
    QVERIFY(wider.has_value());
    QVERIFY(near(wider->halfSize, box().halfSize * 1.5));
    QVERIFY(near(wider->center, box().center));  // the midpoint did not move
    // Pulled far apart or pushed together, the size stays within its bounds.
    const auto huge = gesture.update(
        scene,
        {grabbingAt(left - glm::dvec3(500, 0, 0)), grabbingAt(right + glm::dvec3(500, 0, 0))},
        box());
    QCOMPARE(huge->halfSize.x, RoiHandGesture::kMaxHalfSizeMm);
    const auto tiny = gesture.update(
        scene, {grabbingAt(glm::dvec3(0.0, 1.4, -0.4)), grabbingAt(glm::dvec3(1e-6, 1.4, -0.4))},
        box());
    QCOMPARE(tiny->halfSize.z, RoiHandGesture::kMinHalfSizeMm);
  }

  void aHandJoiningReanchorsWithoutAJump() {
    const HeadsetScene scene = placed();
    RoiHandGesture gesture;
    const glm::dvec3 right(0.1, 1.4, -0.4);
    const auto moved = gesture.update(scene, {HeadsetHand{}, grabbingAt(right)}, box());
    const auto further =
        gesture.update(scene, {HeadsetHand{}, grabbingAt(right + glm::dvec3(0.03, 0, 0))}, *moved);
    // The window applies each frame's ROI, so the next frame starts from it.
    const auto joined = gesture.update(
        scene,
        {grabbingAt(glm::dvec3(-0.1, 1.4, -0.4)), grabbingAt(right + glm::dvec3(0.03, 0, 0))},
        *further);
    QVERIFY(near(joined->center, further->center));
    QVERIFY(near(joined->halfSize, further->halfSize));
  }

  void noGrabNoEditAndAnUntrackedHandIsIgnored() {
    const HeadsetScene scene = placed();
    RoiHandGesture gesture;
    HeadsetHand idle;
    idle.tracked = true;
    QVERIFY(!gesture.update(scene, {idle, idle}, box()).has_value());
    QVERIFY(!gesture.active());
    HeadsetHand lost = grabbingAt({0.0, 1.4, -0.4});
    lost.tracked = false;
    QVERIFY(!gesture.update(scene, {lost, idle}, box()).has_value());
  }

  void grabbingADisabledRoiEnablesItInPlace() {
    RegionOfInterest off = box();
    off.enabled = false;
    RoiHandGesture gesture;
    const auto on = gesture.update(placed(), {grabbingAt({0.0, 1.4, -0.4}), HeadsetHand{}}, off);
    QVERIFY(on && on->enabled);
    QVERIFY(near(on->center, off.center));
  }
};

QTEST_APPLESS_MAIN(RoiHandGestureTest)
#include "RoiHandGestureTest.moc"
