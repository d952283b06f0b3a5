// The pixel size MeshLevelChoice measures a segment's level against: at the nearest point of the
// segment's box, for perspective and orthographic cameras, and none when the box reaches the
// camera.
#include <QtTest>
#include <glm/gtc/matrix_transform.hpp>

#include "render/MeshLevelChoice.h"

using namespace diaphane;
using render::MeshLevelChoice;

namespace {

constexpr glm::ivec2 kSize{200, 100};

Bounds cubeAt(double y, double half) {
  Bounds bounds;
  bounds.extend({-half, y - half, -half});
  bounds.extend({half, y + half, half});
  return bounds;
}

// From y = -100 along +y.
glm::dmat4 viewAlongY() { return glm::lookAt(glm::dvec3(0, -100, 0), {0, 0, 0}, {0, 0, 1}); }

render::SegmentRange withErrors(const Bounds& bounds, std::initializer_list<double> errors) {
  render::SegmentRange range;
  range.bounds = bounds;
  range.levels.push_back({300, 0, 0, 0.0});
  for (const double error : errors) range.levels.push_back({30, 0, 0, error});
  return range;
}

}  // namespace

class MeshLevelChoiceTest : public QObject {
  Q_OBJECT

 private slots:
  void perspectiveMeasuresAtTheNearestCorner() {
    // 90 degrees vertically over 100 pixels: at distance d a pixel is 2 d / 100 mm.
    const glm::dmat4 projection = glm::perspective(glm::radians(90.0), 2.0, 1.0, 1000.0);
    const double pixel =
        MeshLevelChoice::pixelSizeAt(cubeAt(0.0, 10.0), viewAlongY(), projection, kSize);
    QVERIFY(std::abs(pixel - 2.0 * 90.0 / 100.0) < 1e-9);
  }

  void orthographicHasOnePixelSize() {
    const glm::dmat4 projection = glm::ortho(-100.0, 100.0, -50.0, 50.0, 1.0, 1000.0);
    QVERIFY(
        std::abs(MeshLevelChoice::pixelSizeAt(cubeAt(0.0, 10.0), viewAlongY(), projection, kSize) -
                 1.0) < 1e-9);
  }

  void aBoxAroundTheCameraGetsTheNearPlane() {
    const glm::dmat4 projection = glm::perspective(glm::radians(90.0), 2.0, 1.0, 1000.0);
    const double pixel =
        MeshLevelChoice::pixelSizeAt(cubeAt(-100.0, 10.0), viewAlongY(), projection, kSize);
    QVERIFY(std::abs(pixel - 2.0 * 1.0 / 100.0) < 1e-9);
  }

  void eachDrawnSegmentGetsItsLevel() {
    const glm::dmat4 projection = glm::perspective(glm::radians(90.0), 2.0, 1.0, 1000.0);
    // Pixels of 1.8 mm at the near segment, 19.8 mm at the far one.
    const std::vector<render::SegmentRange> segments{
        withErrors(cubeAt(0.0, 10.0), {0.5, 2.0, 8.0}),
        withErrors(cubeAt(900.0, 10.0), {0.5, 2.0, 8.0}), withErrors(cubeAt(0.0, 10.0), {0.5})};
    const std::vector<std::uint8_t> half =
        MeshLevelChoice::choose(segments, {0, 1}, viewAlongY(), projection, kSize, 0.5);
    QCOMPARE(half, (std::vector<std::uint8_t>{1, 3, 0}));  // the third is not drawn
    const std::vector<std::uint8_t> off =
        MeshLevelChoice::choose(segments, {0, 1, 2}, viewAlongY(), projection, kSize, 0.0);
    QCOMPARE(off, (std::vector<std::uint8_t>{0, 0, 0}));
  }
};

QTEST_GUILESS_MAIN(MeshLevelChoiceTest)
#include "MeshLevelChoiceTest.moc"
