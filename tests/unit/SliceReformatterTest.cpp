// The reformatter samples a volume in patient space: on a linear ramp trilinear interpolation is
// exact, so every pixel of every orientation must equal the ramp at its patient position, for
// axis-aligned, flipped, rotated and sheared index->patient matrices; outside reads NaN.
#include <QtTest>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "geometry/SliceReformatter.h"

using namespace diaphane;

Q_DECLARE_METATYPE(glm::dmat4)

namespace {

const glm::ivec3 kDims(12, 10, 8);

double ramp(const glm::dvec3& index) {
  return 3.0 * index.x + 5.0 * index.y + 7.0 * index.z - 200.0;
}

Volume rampVolume(const glm::dmat4& indexToPatient) {
  std::vector<std::int16_t> voxels;
  for (int k = 0; k < kDims.z; ++k) {
    for (int j = 0; j < kDims.y; ++j) {
      for (int i = 0; i < kDims.x; ++i)
        voxels.push_back(static_cast<std::int16_t>(ramp({i, j, k})));
    }
  }
  return Volume(kDims, indexToPatient, std::move(voxels));
}

glm::dmat4 fromColumns(const glm::dvec3& x, const glm::dvec3& y, const glm::dvec3& z,
                       const glm::dvec3& origin) {
  return glm::dmat4(glm::dvec4(x, 0.0), glm::dvec4(y, 0.0), glm::dvec4(z, 0.0),
                    glm::dvec4(origin, 1.0));
}

glm::dmat4 axisAligned() { return fromColumns({0.8, 0, 0}, {0, 1.2, 0}, {0, 0, 2.5}, {-5, 3, 10}); }
glm::dmat4 flipped() { return fromColumns({-0.8, 0, 0}, {0, 1.2, 0}, {0, 0, -2.5}, {20, 3, 40}); }
glm::dmat4 rotated() {
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), {7.0, -4.0, 2.0});
  m = glm::rotate(m, glm::radians(30.0), {0.0, 0.0, 1.0});
  m = glm::rotate(m, glm::radians(20.0), {1.0, 0.0, 0.0});
  return glm::scale(m, {1.0, 1.5, 2.0});
}
glm::dmat4 sheared() { return fromColumns({1, 0, 0}, {0, 1, 0}, {0, 0.4, 2}, {0, 0, 0}); }

bool within(const glm::dvec3& index, double low, double highOffset) {
  const glm::dvec3 high = glm::dvec3(kDims) - 1.0 + highOffset;
  return glm::all(glm::greaterThanEqual(index, glm::dvec3(low))) &&
         glm::all(glm::lessThanEqual(index, high));
}

}  // namespace

class SliceReformatterTest : public QObject {
  Q_OBJECT
 private slots:
  void everyPixelMatchesTheRamp_data() {
    QTest::addColumn<glm::dmat4>("indexToPatient");
    QTest::newRow("axis-aligned") << axisAligned();
    QTest::newRow("flipped x and z") << flipped();
    QTest::newRow("rotated") << rotated();
    QTest::newRow("sheared") << sheared();
  }
  void everyPixelMatchesTheRamp() {
    QFETCH(glm::dmat4, indexToPatient);
    const Volume volume = rampVolume(indexToPatient);
    const SliceReformatter reformatter(volume);
    const glm::dmat4 toIndex = glm::inverse(indexToPatient);
    const glm::dvec3 centre = volume.toPatient((glm::dvec3(kDims) - 1.0) * 0.5 + 0.3);
    for (const SliceOrientation orientation :
         {SliceOrientation::Axial, SliceOrientation::Coronal, SliceOrientation::Sagittal}) {
      const SlicePlane plane(orientation, centre);
      const SliceImage image = reformatter.reformat(plane, 0.7);
      QVERIFY(!image.empty());
      int exact = 0;
      for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
          const glm::dvec3 index(toIndex *
                                 glm::dvec4(plane.toPatient(image.pixelCentre(x, y)), 1.0));
          const float value = image.at(x, y);
          if (within(index, 0.0, 0.0)) {
            QVERIFY2(std::abs(static_cast<double>(value) - ramp(index)) < 1e-3,
                     qPrintable(QString("%1 at (%2, %3): %4 instead of %5")
                                    .arg(sliceOrientationName(orientation))
                                    .arg(x)
                                    .arg(y)
                                    .arg(static_cast<double>(value))
                                    .arg(ramp(index))));
            ++exact;
          } else if (!within(index, -0.5 - 1e-9, 0.5 + 1e-9)) {
            QVERIFY2(std::isnan(value), qPrintable(QString("(%1, %2) outside").arg(x).arg(y)));
          }
        }
      }
      QVERIFY2(exact > 20, qPrintable(QString::number(exact)));
    }
  }

  void flippedVolumeShowsThePatientsLeftOnTheRight() {
    // x runs towards the patient's right in index space here, so index i falls left to right.
    const Volume volume = rampVolume(flipped());
    const SliceReformatter reformatter(volume);
    const SlicePlane axial(SliceOrientation::Axial, volume.toPatient({5.0, 5.0, 4.0}));
    const SliceImage image = reformatter.reformat(axial);
    const int row = image.height / 2;
    QVERIFY(image.at(1, row) > image.at(image.width - 2, row));
    QCOMPARE(image.pixelSize, 0.8);
  }

  void pointSamples() {
    const Volume volume = rampVolume(rotated());
    const SliceReformatter reformatter(volume);
    QVERIFY(std::abs(reformatter.sample(volume.toPatient({2.25, 3.5, 4.75})) -
                     ramp({2.25, 3.5, 4.75})) < 1e-3);
    QVERIFY(std::isnan(reformatter.sample(volume.toPatient({-0.6, 3.0, 3.0}))));
    QCOMPARE(reformatter.voxelValue(volume.toPatient({3.2, 4.4, 5.1})).value_or(0),
             volume.at(3, 4, 5));
    QVERIFY(!reformatter.voxelValue(volume.toPatient({3.0, 4.0, 7.6})).has_value());
  }

  void slicesStepOneVoxelAlongTheNormal() {
    const Volume alignedVolume = rampVolume(axisAligned());
    const SliceReformatter aligned(alignedVolume);
    SliceRange range = aligned.sliceRange({0.0, 0.0, 1.0});
    QCOMPARE(range.count, kDims.z);
    QCOMPARE(range.step, 2.5);
    QCOMPARE(range.first, 10.0);
    QCOMPARE(range.last, 10.0 + 7 * 2.5);
    QCOMPARE(range.indexOf(16.0), 2);
    QCOMPARE(range.indexOf(-100.0), 0);
    QCOMPARE(range.positionOf(3), 17.5);
    range = aligned.sliceRange({-1.0, 0.0, 0.0});
    QCOMPARE(range.count, kDims.x);
    QCOMPARE(range.step, 0.8);
    const Volume flippedVolume = rampVolume(flipped());
    QCOMPARE(SliceReformatter(flippedVolume).sliceRange({0.0, 0.0, 1.0}).count, kDims.z);
    // A gantry tilt leaves the slice spacing along z unchanged.
    const Volume tilted = rampVolume(sheared());
    QCOMPARE(SliceReformatter(tilted).sliceStep({0.0, 0.0, 1.0}), 2.0);
    // Rotated 30 degrees about z: the x index axis is the closest to a sagittal normal.
    const Volume turned =
        rampVolume(glm::rotate(glm::dmat4(1.0), glm::radians(30.0), {0.0, 0.0, 1.0}));
    QCOMPARE(SliceReformatter(turned).sliceStep({-1.0, 0.0, 0.0}), std::cos(glm::radians(30.0)));
    QCOMPARE(SliceReformatter(turned).sliceRange({0.0, 0.0, 1.0}).count, kDims.z);
  }
};

QTEST_APPLESS_MAIN(SliceReformatterTest)
#include "SliceReformatterTest.moc"
