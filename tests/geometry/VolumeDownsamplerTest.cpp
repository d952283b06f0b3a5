// VolumeDownsampler: the box of the volume stays exactly where it was, the voxels are area-weighted
// averages of the ones they cover (even, odd and non-integer reductions), and the fitting sizes
// respect the per-axis limit and the voxel budget.
#include <QtTest>
#include <glm/gtc/matrix_transform.hpp>
#include <numeric>
#include <random>

#include "geometry/VolumeDownsampler.h"

using namespace diaphane;

namespace {

Volume volumeOf(glm::ivec3 dims, const glm::dmat4& indexToPatient,
                const std::function<int(glm::ivec3)>& value) {
  std::vector<std::int16_t> voxels;
  for (int z = 0; z < dims.z; ++z) {
    for (int y = 0; y < dims.y; ++y) {
      for (int x = 0; x < dims.x; ++x)
        voxels.push_back(static_cast<std::int16_t>(value({x, y, z})));
    }
  }
  return Volume(dims, indexToPatient, std::move(voxels));
}

// Oblique, sheared and anisotropic: the geometry check must not depend on an axis-aligned grid.
glm::dmat4 obliqueMatrix() {
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), glm::dvec3(-120.0, 35.5, 410.0));
  m = glm::rotate(m, glm::radians(23.0), glm::normalize(glm::dvec3(1.0, 2.0, 0.5)));
  m = glm::scale(m, glm::dvec3(0.7, 0.9, 2.5));
  m[2][0] += 0.3;  // gantry tilt shear
  return m;
}

void expectNear(const glm::dvec3& a, const glm::dvec3& b) {
  QVERIFY2(glm::length(a - b) < 1e-9, qPrintable(QStringLiteral("(%1, %2, %3) vs (%4, %5, %6)")
                                                     .arg(a.x)
                                                     .arg(a.y)
                                                     .arg(a.z)
                                                     .arg(b.x)
                                                     .arg(b.y)
                                                     .arg(b.z)));
}

double patientIntegral(const Volume& volume) {
  const glm::dvec3 s = volume.spacing();
  const double sum = std::accumulate(volume.voxels().begin(), volume.voxels().end(), 0.0);
  return sum * s.x * s.y * s.z;
}

}  // namespace

class VolumeDownsamplerTest : public QObject {
  Q_OBJECT

 private slots:
  void theBoxStaysAndTheVoxelsGrow() {
    const Volume volume =
        volumeOf({17, 10, 9}, obliqueMatrix(), [](glm::ivec3 i) { return i.x + i.y + i.z; });
    const glm::ivec3 smaller(6, 10, 4);
    const Volume reduced = VolumeDownsampler::downsample(volume, smaller);
    QCOMPARE(reduced.dimensions(), smaller);
    for (int corner = 0; corner < 8; ++corner) {
      const auto cornerOf = [corner](glm::ivec3 dims) {
        return glm::dvec3((corner & 1) ? dims.x - 0.5 : -0.5, (corner & 2) ? dims.y - 0.5 : -0.5,
                          (corner & 4) ? dims.z - 0.5 : -0.5);
      };
      expectNear(reduced.toPatient(cornerOf(smaller)),
                 volume.toPatient(cornerOf(volume.dimensions())));
    }
    const glm::dvec3 factor = glm::dvec3(volume.dimensions()) / glm::dvec3(smaller);
    expectNear(reduced.spacing(), volume.spacing() * factor);
  }

  void anEvenReductionAveragesPairs() {
    const Volume volume = volumeOf({4, 2, 2}, glm::dmat4(1.0),
                                   [](glm::ivec3 i) { return 10 * i.x + 100 * i.y + 1000 * i.z; });
    const Volume reduced = VolumeDownsampler::downsample(volume, {2, 1, 1});
    // Mean of x in {0,1} and {2,3}, y in {0,1}, z in {0,1}.
    QCOMPARE(reduced.at(0, 0, 0), std::int16_t(5 + 50 + 500));
    QCOMPARE(reduced.at(1, 0, 0), std::int16_t(25 + 50 + 500));
  }

  // Three voxels into two: each new voxel covers one and a half old ones.
  void anOddReductionWeighsByCoverage() {
    const Volume volume =
        volumeOf({3, 1, 1}, glm::dmat4(1.0), [](glm::ivec3 i) { return 3 * i.x; });  // 0, 3, 6
    const Volume reduced = VolumeDownsampler::downsample(volume, {2, 1, 1});
    QCOMPARE(reduced.at(0, 0, 0), std::int16_t(1));  // (0 + 0.5 * 3) / 1.5
    QCOMPARE(reduced.at(1, 0, 0), std::int16_t(5));  // (0.5 * 3 + 6) / 1.5
    // Seven into three along z, with extreme values: the result stays within the input's range.
    const Volume extremes = volumeOf({1, 1, 7}, glm::dmat4(1.0),
                                     [](glm::ivec3 i) { return i.z % 2 == 0 ? -32768 : 32767; });
    const Volume z = VolumeDownsampler::downsample(extremes, {1, 1, 3});
    // Voxel 0 covers z in [0, 7/3): 1 of -32768, 1 of 32767, 1/3 of -32768.
    QCOMPARE(z.at(0, 0, 0),
             std::int16_t(std::lround((-32768.0 * (4.0 / 3.0) + 32767.0) / (7.0 / 3.0))));
  }

  // The integral over the box (value times voxel volume) is kept up to the rounding to int16.
  void theMeanOfTheVolumeIsKept() {
    std::mt19937 random(7);
    std::uniform_int_distribution<int> hu(-1000, 2000);
    const Volume volume =
        volumeOf({23, 14, 11}, obliqueMatrix(), [&](glm::ivec3) { return hu(random); });
    const Volume reduced = VolumeDownsampler::downsample(volume, {9, 5, 4});
    const glm::dvec3 s = reduced.spacing();
    const double roundingBound = 0.5 * static_cast<double>(reduced.voxelCount()) * s.x * s.y * s.z;
    QVERIFY(std::abs(patientIntegral(reduced) - patientIntegral(volume)) <= roundingBound);
  }

  void aVolumeThatFitsIsLeftAlone() {
    QCOMPARE(VolumeDownsampler::fittingDimensions({512, 512, 300}, 2048, 0),
             glm::ivec3(512, 512, 300));
    const Volume volume =
        volumeOf({5, 4, 3}, obliqueMatrix(), [](glm::ivec3 i) { return i.x * i.y - i.z; });
    const Volume same = VolumeDownsampler::downsample(volume, volume.dimensions());
    QVERIFY(std::equal(same.voxels().begin(), same.voxels().end(), volume.voxels().begin()));
    QVERIFY(same.indexToPatient() == volume.indexToPatient());
  }

  void theFittingSizeRespectsBothLimits() {
    QCOMPARE(VolumeDownsampler::fittingDimensions({600, 300, 100}, 256, 0),
             glm::ivec3(256, 256, 100));
    // An exact factor (half of each axis for an eighth of the voxels) is not lost to rounding.
    QCOMPARE(VolumeDownsampler::fittingDimensions({40, 40, 40}, 2048, 8000), glm::ivec3(20));
    const glm::ivec3 budgeted =
        VolumeDownsampler::fittingDimensions({512, 512, 400}, 2048, 10'000'000);
    const auto voxels = static_cast<std::uint64_t>(budgeted.x) *
                        static_cast<std::uint64_t>(budgeted.y) *
                        static_cast<std::uint64_t>(budgeted.z);
    QVERIFY(voxels <= 10'000'000);
    QVERIFY(voxels > 9'000'000);  // the largest that fits, not any that fits
    QVERIFY(std::abs(budgeted.x - budgeted.z * 512.0 / 400.0) <=
            2.0);  // the same factor on each axis
  }

  void impossibleSizesAreRefused() {
    const Volume volume = volumeOf({4, 4, 4}, glm::dmat4(1.0), [](glm::ivec3) { return 0; });
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             (void)VolumeDownsampler::downsample(volume, {5, 4, 4}));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             (void)VolumeDownsampler::downsample(volume, {0, 4, 4}));
  }
};

QTEST_APPLESS_MAIN(VolumeDownsamplerTest)
#include "VolumeDownsamplerTest.moc"
