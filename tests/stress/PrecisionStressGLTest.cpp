// Depth and sampling precision at the extremes, GL vs the CPU reference at the GPU's sampling
// (max 2 LSB, >= 99.9 % of pixels within 1 LSB) and vs closed forms:
// - near planes from 0.01 mm and far planes up to 10 m (matrices built here: Camera::projection
//   fits the planes to the scene), with translucent and opaque quads 1/1000 of their distance
//   apart: the mesh depth order must not collapse (the opaque pre-pass uses window z, whose
//   precision a 0.01 mm near plane spends almost entirely in the first millimetres);
// - voxel spacing from 0.01 to 10 mm and anisotropy of 1:20 on either axis, with the transfer
//   function's unit distance one voxel so that every volume looks alike: the image matches the
//   reference, and a homogeneous slab matches T = (1 - a)^(L / unit) within 1 LSB (the closed
//   form of HybridRendererAccuracyGLTest); also one volume far from the patient origin.
#include <QtTest>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "GlRenderHarness.h"
#include "StressChecks.h"
#include "SyntheticScenes.h"
#include "reference/Compositing.h"
#include "reference/PixelRay.h"
#include "reference/RayClipper.h"

Q_DECLARE_METATYPE(glm::dvec3)
Q_DECLARE_METATYPE(glm::ivec3)

using namespace diaphane;
using diaphane::test::GlRenderHarness;

namespace {

constexpr glm::ivec2 kMeshSize{96, 72};
constexpr glm::ivec2 kVolumeSize{80, 60};

// Quads in front of an eye at the origin that looks along +y, at `distance`, turned 25 degrees
// about z so that depth varies across them: an opaque blue quad filling most of the view, a
// translucent red one on the left and an opaque green one on the right, both `distance` / 1000
// in front of it (along the quads' normal).
Case depthRangeScene(double distance) {
  const double s = distance;
  const double angle = glm::radians(25.0);
  const glm::dvec3 across(std::cos(angle), std::sin(angle), 0.0);
  const glm::dvec3 up(0.0, 0.0, 1.0);
  const glm::dvec3 towardsEye = -glm::dvec3(-std::sin(angle), std::cos(angle), 0.0) * (s * 1e-3);
  const glm::dvec3 centre(0.0, s, 0.0);
  Case scene;
  scene.name = "depth range";
  test::addSegment(
      scene, "red",
      test::quadMesh(centre + towardsEye - 0.1 * s * across, 0.12 * s * across, 0.15 * s * up),
      {1.0F, 0.15F, 0.1F}, 0.5F);
  test::addSegment(scene, "blue", test::quadMesh(centre, 0.2 * s * across, 0.2 * s * up),
                   {0.1F, 0.2F, 1.0F}, 1.0F);
  test::addSegment(
      scene, "green",
      test::quadMesh(centre + towardsEye + 0.1 * s * across, 0.08 * s * across, 0.15 * s * up),
      {0.1F, 0.9F, 0.2F}, 1.0F);
  scene.visualState.renderMode = RenderMode::MeshesOnly;
  return scene;
}

std::shared_ptr<Volume> volumeAround(const glm::dvec3& centre, glm::ivec3 dims,
                                     const glm::dvec3& spacing,
                                     const std::function<int(glm::dvec3)>& valueAtUnit) {
  std::vector<std::int16_t> voxels;
  voxels.reserve(static_cast<std::size_t>(dims.x) * static_cast<std::size_t>(dims.y) *
                 static_cast<std::size_t>(dims.z));
  for (int k = 0; k < dims.z; ++k) {
    for (int j = 0; j < dims.y; ++j) {
      for (int i = 0; i < dims.x; ++i) {
        // The voxel centre in [-1, 1]^3 of the box, whatever the spacing.
        const glm::dvec3 unit = (2.0 * glm::dvec3(i, j, k) + 1.0) / glm::dvec3(dims) - 1.0;
        voxels.push_back(static_cast<std::int16_t>(valueAtUnit(unit)));
      }
    }
  }
  glm::dmat4 indexToPatient = glm::scale(glm::dmat4(1.0), spacing);
  indexToPatient[3] = glm::dvec4(centre - 0.5 * (glm::dvec3(dims) - 1.0) * spacing, 1.0);
  return std::make_shared<Volume>(dims, indexToPatient, std::move(voxels));
}

// A camera looking at the volume obliquely, so that rays cross every axis' spacing.
Camera obliqueCamera(const Case& scene, glm::ivec2 size) {
  Camera camera =
      *Camera::named("anterior", scene.sceneBounds(), static_cast<double>(size.x) / size.y);
  const double distance = glm::length(camera.position - camera.focalPoint);
  camera.position = camera.focalPoint + distance * glm::normalize(glm::dvec3(0.35, -1.0, 0.25));
  return camera;
}

double smallest(const glm::dvec3& v) { return std::min({v.x, v.y, v.z}); }

}  // namespace

class PrecisionStressGLTest : public QObject {
  Q_OBJECT

  std::unique_ptr<GlRenderHarness> harness_;

 private slots:
  void initTestCase() { DIAPHANE_START_GL_HARNESS(harness_); }

  void nearAndFarPlanesKeepTheMeshOrder_data() {
    QTest::addColumn<double>("nearPlane");
    QTest::addColumn<double>("farPlane");
    QTest::addColumn<double>("distance");
    QTest::newRow("near 0.01 mm, far 10 m, at 0.05 mm") << 0.01 << 10000.0 << 0.05;
    QTest::newRow("near 0.01 mm, far 10 m, at 30 mm") << 0.01 << 10000.0 << 30.0;
    QTest::newRow("near 0.01 mm, far 10 m, at 300 mm") << 0.01 << 10000.0 << 300.0;
    QTest::newRow("near 0.01 mm, far 10 m, at 9 m") << 0.01 << 10000.0 << 9000.0;
    QTest::newRow("near 1 mm, far 10 m, at 9 m") << 1.0 << 10000.0 << 9000.0;
    QTest::newRow("near 0.01 mm, far 1 m, at 0.9 m") << 0.01 << 1000.0 << 900.0;
    QTest::newRow("near 0.01 mm, far 0.5 m, at 0.45 m") << 0.01 << 500.0 << 450.0;
  }

  // The quads reach 1.085 x `distance` at their far edge, inside the far plane.
  void nearAndFarPlanesKeepTheMeshOrder() {
    QFETCH(double, nearPlane);
    QFETCH(double, farPlane);
    QFETCH(double, distance);
    const Case scene = depthRangeScene(distance);
    harness_->setCase(scene);
    const glm::dmat4 view =
        glm::lookAt(glm::dvec3(0.0), glm::dvec3(0.0, 1.0, 0.0), glm::dvec3(0.0, 0.0, 1.0));
    const glm::dmat4 projection = glm::perspective(
        glm::radians(30.0), static_cast<double>(kMeshSize.x) / kMeshSize.y, nearPlane, farPlane);
    const std::string name = "depth-range-" + std::string(QTest::currentDataTag());
    const auto outcome = test::stress::checkAgainstReference(*harness_, name, scene.visualState,
                                                             view, projection, kMeshSize);
    qInfo("%s", outcome.summary.c_str());
    QVERIFY2(outcome.problems.empty(), outcome.problems.c_str());
    // Closed form at two pixels: left of centre, red over opaque blue (blue shows through);
    // right of centre, opaque green alone.
    const auto at = [&](const std::vector<std::uint8_t>& rgba, int x, int channel) {
      return int{rgba[test::stress::topDownOffset(kMeshSize, x, kMeshSize.y / 2) +
                      static_cast<std::size_t>(channel)]};
    };
    const int left = kMeshSize.x / 2 - kMeshSize.x / 6;
    const int right = kMeshSize.x / 2 + kMeshSize.x / 8;
    QVERIFY2(at(outcome.frame.rgba, left, 0) > 100 && at(outcome.frame.rgba, left, 2) > 60,
             "left: red over blue expected");
    QVERIFY2(at(outcome.frame.rgba, right, 1) > at(outcome.frame.rgba, right, 2) + 100,
             "right: the opaque green in front expected");
    QCOMPARE(outcome.frame.statistics.maxListLength >= 2, true);
  }

  void voxelSpacingAndAnisotropy_data() {
    QTest::addColumn<glm::dvec3>("spacing");
    QTest::addColumn<glm::ivec3>("dims");
    QTest::addColumn<glm::dvec3>("centre");
    QTest::newRow("0.01 mm") << glm::dvec3(0.01) << glm::ivec3(24) << glm::dvec3(0.0);
    QTest::newRow("0.1 mm") << glm::dvec3(0.1) << glm::ivec3(24) << glm::dvec3(0.0);
    QTest::newRow("1 mm") << glm::dvec3(1.0) << glm::ivec3(24) << glm::dvec3(0.0);
    QTest::newRow("10 mm") << glm::dvec3(10.0) << glm::ivec3(24) << glm::dvec3(0.0);
    QTest::newRow("1:20 in z") << glm::dvec3(0.5, 0.5, 10.0) << glm::ivec3(48, 48, 3)
                               << glm::dvec3(0.0);
    QTest::newRow("20:1 in x") << glm::dvec3(10.0, 0.5, 0.5) << glm::ivec3(3, 48, 48)
                               << glm::dvec3(0.0);
    // Far from the patient origin, where float32 positions have 1/170 of a voxel of precision.
    QTest::newRow("0.01 mm, 800 mm off the origin")
        << glm::dvec3(0.01) << glm::ivec3(24) << glm::dvec3(-250.0, 300.0, 800.0);
  }

  void voxelSpacingAndAnisotropy() {
    QFETCH(glm::dvec3, spacing);
    QFETCH(glm::ivec3, dims);
    QFETCH(glm::dvec3, centre);
    const std::string tag = QTest::currentDataTag();
    const double unit = smallest(spacing);
    {
      // A structured volume: a soft ball with a ripple, the same in box units for every spacing.
      Case scene;
      scene.name = "spacing";
      scene.volume = volumeAround(centre, dims, spacing, [](glm::dvec3 u) {
        const double r = glm::length(u);
        return static_cast<int>(
            std::lround(900.0 * std::max(0.0, 1.0 - r) + 120.0 * std::sin(5.0 * u.x + 3.0 * u.z)));
      });
      VisualState& state = scene.visualState;
      state.renderMode = RenderMode::VolumeOnly;
      state.windowing = {400.0, 1000.0};
      state.transferFunction.points = {{0.0, {0.2F, 0.4F, 1.0F, 0.0F}},
                                       {400.0, {1.0F, 0.6F, 0.3F, 0.08F}},
                                       {800.0, {1.0F, 1.0F, 1.0F, 0.3F}}};
      state.transferFunction.unitDistanceMm = unit;
      harness_->setCase(scene);
      const Camera camera = obliqueCamera(scene, kVolumeSize);
      const auto outcome = test::stress::checkAgainstReference(*harness_, "spacing-" + tag, scene,
                                                               state, camera, kVolumeSize);
      qInfo("%s", outcome.summary.c_str());
      QVERIFY2(outcome.problems.empty(), outcome.problems.c_str());
      QCOMPARE(harness_->stepMm(), unit / 2.0);
    }
    {
      // The homogeneous slab: alpha a per voxel, so T = (1 - a)^(L / unit) along each ray.
      const float alpha = 0.05F;
      Case slab;
      slab.name = "slab";
      slab.volume = volumeAround(centre, dims, spacing, [](glm::dvec3) { return 100; });
      test::useConstantTransferFunction(slab.visualState, {1.0F, 1.0F, 1.0F}, alpha);
      slab.visualState.transferFunction.unitDistanceMm = unit;
      slab.visualState.renderMode = RenderMode::VolumeOnly;
      harness_->setCase(slab);
      const Camera camera = obliqueCamera(slab, kVolumeSize);
      const auto outcome = test::stress::checkAgainstReference(
          *harness_, "slab-" + tag, slab, slab.visualState, camera, kVolumeSize);
      QVERIFY2(outcome.problems.empty(), outcome.problems.c_str());
      const glm::dmat4 inverse =
          glm::inverse(GlRenderHarness::projectionFor(camera, kVolumeSize, slab) * camera.view());
      std::vector<std::uint8_t> expected(outcome.frame.rgba.size(), 255);
      int inside = 0;
      for (int y = 0; y < kVolumeSize.y; ++y) {
        for (int x = 0; x < kVolumeSize.x; ++x) {
          const auto ray = reference::PixelRay::through({x + 0.5, y + 0.5}, kVolumeSize, inverse);
          const auto box = reference::RayClipper::volumeBox(ray, slab.volume->patientToIndex(),
                                                            slab.volume->dimensions());
          const double length = box.empty() ? 0.0 : box.exit - box.enter;
          inside += length > 0.0 ? 1 : 0;
          const double opacity = 1.0 - std::pow(1.0 - static_cast<double>(alpha), length / unit);
          const std::size_t offset = test::stress::topDownOffset(kVolumeSize, x, y);
          for (std::size_t channel = 0; channel < 3; ++channel)
            expected[offset + channel] = reference::Compositing::toByte(opacity);
        }
      }
      QVERIFY(inside > kVolumeSize.x * kVolumeSize.y / 10);
      // Within 1 LSB, as in HybridRendererAccuracyGLTest. Far from the origin the GPU's float32
      // patient coordinates carry 6e-5 mm (1/170 voxel) of error, which moves the box's
      // silhouette by a fraction of a pixel: there, the render tests' 2 LSB / 99.9 % within 1.
      const bool offOrigin = glm::length(centre) > 0.0;
      const std::string closed =
          test::stress::closedFormProblems("slab-closed-form-" + tag, outcome.frame, expected, {},
                                           offOrigin ? 2 : 1, offOrigin ? 0.999 : 0.0);
      QVERIFY2(closed.empty(), closed.c_str());
    }
  }
};

QTEST_MAIN(PrecisionStressGLTest)
#include "PrecisionStressGLTest.moc"
