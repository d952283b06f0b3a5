// Our mask-to-surface pipeline against analytic shapes and against VTK's discrete flying edges.
// Tolerances: 1 % of the analytic volume and area (smoothed, decimated output); 2 % of VTK's
// result for the same voxels. The resolutions are chosen so that the voxel staircase is small
// compared with 1 %: radii of 20+ voxels, which a real organ at 1-3 mm also has.
#include <vtkDiscreteFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkMassProperties.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkWindowedSincPolyDataFilter.h>
#include <QtTest>
#include <chrono>
#include <random>

#include "LabelPhantom.h"
#include "geometry/MeshTopology.h"
#include "geometry/SurfaceExtractor.h"

using namespace diaphane;
using diaphane::test::Ellipsoid;

namespace {

double relativeError(double value, double reference) {
  return std::abs(value - reference) / reference;
}

void verifyClosedOutward(const Mesh& mesh) {
  const TopologyReport report = MeshTopology::analyse(mesh);
  QVERIFY2(report.watertight(), qPrintable(QString("boundary %1 non-manifold %2 degenerate %3")
                                               .arg(report.boundaryEdges)
                                               .arg(report.nonManifoldEdges)
                                               .arg(report.degenerateTriangles)));
  QVERIFY(report.consistentlyOriented());
  QVERIFY(mesh.signedVolume() > 0.0);
  QCOMPARE(mesh.normals.size(), mesh.positions.size());
}

// VTK's surface of the same voxels, measured in index space and scaled by the voxel volume
// (volume) - area is compared only for isotropic grids, where it scales by spacing^2.
struct OracleMeasures {
  double volume = 0.0;
  double area = 0.0;
};

OracleMeasures vtkOracle(const Volume& labels, int label, int smoothingIterations,
                         double passBand) {
  vtkNew<vtkImageData> image;
  const glm::ivec3 d = labels.dimensions();
  image->SetDimensions(d.x + 2, d.y + 2, d.z + 2);  // padded so the surface closes
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* scalars = static_cast<unsigned char*>(image->GetScalarPointer());
  std::fill(scalars, scalars + (d.x + 2) * (d.y + 2) * (d.z + 2), 0);
  for (int k = 0; k < d.z; ++k) {
    for (int j = 0; j < d.y; ++j) {
      for (int i = 0; i < d.x; ++i) {
        if (labels.at(i, j, k) == label)
          scalars[(i + 1) + (d.x + 2) * ((j + 1) + (d.y + 2) * (k + 1))] = 1;
      }
    }
  }
  vtkNew<vtkDiscreteFlyingEdges3D> flyingEdges;
  flyingEdges->SetInputData(image);
  flyingEdges->SetValue(0, label == 0 ? 1.0 : 1.0);
  flyingEdges->ComputeNormalsOff();
  vtkNew<vtkWindowedSincPolyDataFilter> smoother;
  vtkNew<vtkMassProperties> mass;
  if (smoothingIterations > 0) {
    smoother->SetInputConnection(flyingEdges->GetOutputPort());
    smoother->SetNumberOfIterations(smoothingIterations);
    smoother->SetPassBand(passBand);
    smoother->NormalizeCoordinatesOn();
    smoother->BoundarySmoothingOff();
    smoother->FeatureEdgeSmoothingOff();
    smoother->NonManifoldSmoothingOn();
    mass->SetInputConnection(smoother->GetOutputPort());
  } else {
    mass->SetInputConnection(flyingEdges->GetOutputPort());
  }
  mass->Update();
  const double voxelVolume = std::abs(glm::determinant(glm::dmat3(labels.indexToPatient())));
  const double spacing = labels.spacing().x;
  return {mass->GetVolume() * voxelVolume, mass->GetSurfaceArea() * spacing * spacing};
}

double voxelCountVolume(const Volume& labels, int label) {
  std::size_t count = 0;
  for (const auto v : labels.voxels()) count += v == label ? 1U : 0U;
  return static_cast<double>(count) *
         std::abs(glm::determinant(glm::dmat3(labels.indexToPatient())));
}

}  // namespace

class SurfaceExtractorTest : public QObject {
  Q_OBJECT
 private slots:
  void sphereMatchesAnalyticVolumeAndArea() {
    const Ellipsoid sphere{{0.0, 0.0, 0.0}, glm::dvec3(20.0), 1};
    const glm::ivec3 dims(48, 48, 48);
    const Volume labels = test::labelVolume(
        dims, test::gridMatrix(dims, glm::dvec3(1.0), 0.0, {0, 0, 1}, false), {sphere});
    const Mesh mesh = SurfaceExtractor::extract(labels, 1);
    verifyClosedOutward(mesh);
    const double volumeError = relativeError(mesh.signedVolume(), sphere.volume());
    const double areaError = relativeError(mesh.surfaceArea(), sphere.area());
    qInfo("sphere r=20 voxels: volume error %.3f %%, area error %.3f %%, %zu triangles",
          100 * volumeError, 100 * areaError, mesh.triangleCount());
    QVERIFY(volumeError < 0.01);
    QVERIFY(areaError < 0.01);
  }

  void rotatedAnisotropicEllipsoidMatchesAnalytic_data() {
    QTest::addColumn<bool>("mirrored");
    QTest::newRow("rotated") << false;
    QTest::newRow("rotated and mirrored") << true;
  }
  void rotatedAnisotropicEllipsoidMatchesAnalytic() {
    QFETCH(bool, mirrored);
    const Ellipsoid ellipsoid{{1.3, -2.1, 0.7}, {32.0, 24.0, 18.0}, 3};
    const glm::ivec3 dims(90, 80, 36);
    const glm::dmat4 matrix =
        test::gridMatrix(dims, {0.8, 0.7, 1.5}, 27.0, {1.0, 2.0, 0.5}, mirrored);
    const Volume labels = test::labelVolume(dims, matrix, {ellipsoid});
    const Mesh mesh = SurfaceExtractor::extract(labels, 3);
    verifyClosedOutward(mesh);
    const double volumeError = relativeError(mesh.signedVolume(), ellipsoid.volume());
    const double areaError = relativeError(mesh.surfaceArea(), ellipsoid.area());
    qInfo(
        "ellipsoid 32x24x18 mm, spacing 0.8x0.7x1.5, rotated%s: volume error %.3f %%, area error "
        "%.3f %%",
        mirrored ? "+mirrored" : "", 100 * volumeError, 100 * areaError);
    QVERIFY(volumeError < 0.01);
    QVERIFY(areaError < 0.01);
    // The mesh lies where the voxels are: its centre is the ellipsoid's.
    const Bounds box = mesh.bounds();
    QVERIFY(glm::length((box.min + box.max) * 0.5 - ellipsoid.centre) < 1.0);
  }

  // Unsmoothed and smoothed, against VTK's flying edges (+ windowed sinc with the same pass band).
  // Both tools place vertices at edge midpoints of the same voxels, so the unsmoothed volumes
  // must agree closely; smoothing filters differ (Taubin vs windowed sinc) but both keep volume.
  void agreesWithVtkFlyingEdges() {
    const Ellipsoid ellipsoid{{0.0, 0.0, 0.0}, {22.0, 16.0, 12.0}, 2};
    const glm::ivec3 dims(52, 40, 32);
    const Volume labels = test::labelVolume(
        dims, test::gridMatrix(dims, glm::dvec3(1.0), 0.0, {0, 0, 1}, false), {ellipsoid});
    SurfaceOptions raw;
    raw.smoothingIterations = 0;
    raw.decimateTargetReduction = 0.0;
    const Mesh rawMesh = SurfaceExtractor::extract(labels, 2, raw);
    verifyClosedOutward(rawMesh);
    const OracleMeasures rawOracle = vtkOracle(labels, 2, 0, 0.1);
    SurfaceOptions smoothOnly;
    smoothOnly.decimateTargetReduction = 0.0;
    const Mesh smoothMesh = SurfaceExtractor::extract(labels, 2, smoothOnly);
    const OracleMeasures smoothOracle = vtkOracle(labels, 2, smoothOnly.smoothingIterations, 0.1);
    const double voxels = voxelCountVolume(labels, 2);
    qInfo("raw volume ours %.1f vtk %.1f voxels %.1f analytic %.1f; raw area ours %.1f vtk %.1f",
          rawMesh.signedVolume(), rawOracle.volume, voxels, ellipsoid.volume(),
          rawMesh.surfaceArea(), rawOracle.area);
    qInfo("smoothed volume ours %.1f vtk %.1f; smoothed area ours %.1f vtk %.1f analytic %.1f",
          smoothMesh.signedVolume(), smoothOracle.volume, smoothMesh.surfaceArea(),
          smoothOracle.area, ellipsoid.area());
    QVERIFY(relativeError(rawMesh.signedVolume(), rawOracle.volume) < 0.02);
    QVERIFY(relativeError(smoothMesh.signedVolume(), smoothOracle.volume) < 0.02);
    QVERIFY(relativeError(smoothMesh.surfaceArea(), smoothOracle.area) < 0.02);
  }

  void decimationKeepsWatertightAndVolume_data() {
    QTest::addColumn<double>("reduction");
    QTest::newRow("50 %") << 0.5;
    QTest::newRow("80 %") << 0.8;
    QTest::newRow("90 %") << 0.9;
  }
  void decimationKeepsWatertightAndVolume() {
    QFETCH(double, reduction);
    const Ellipsoid ellipsoid{{0.0, 0.0, 0.0}, {22.0, 16.0, 12.0}, 1};
    const glm::ivec3 dims(52, 40, 32);
    const Volume labels = test::labelVolume(
        dims, test::gridMatrix(dims, glm::dvec3(1.0), 10.0, {0, 1, 0}, false), {ellipsoid});
    SurfaceOptions full;
    full.decimateTargetReduction = 0.0;
    SurfaceOptions decimated;
    decimated.decimateTargetReduction = reduction;
    const Mesh before = SurfaceExtractor::extract(labels, 1, full);
    const Mesh after = SurfaceExtractor::extract(labels, 1, decimated);
    verifyClosedOutward(after);
    const double kept =
        static_cast<double>(after.triangleCount()) / static_cast<double>(before.triangleCount());
    const double volumeChange = relativeError(after.signedVolume(), before.signedVolume());
    qInfo("decimation %.0f %%: kept %.3f of %zu triangles, volume change %.4f %%", 100 * reduction,
          kept, before.triangleCount(), 100 * volumeChange);
    QVERIFY(kept < 1.0 - reduction + 0.05);
    QVERIFY(volumeChange < 0.01);
  }

  // Random voxels make every awkward configuration (edge- and corner-only contacts, one-voxel
  // holes); the surface must still be a closed, oriented manifold through every step.
  void noisyMaskStaysManifold() {
    const glm::ivec3 dims(30, 28, 26);
    std::mt19937 random(12345);
    std::bernoulli_distribution inside(0.35);
    std::vector<std::int16_t> voxels(static_cast<std::size_t>(dims.x * dims.y * dims.z));
    for (auto& v : voxels) v = inside(random) ? 5 : 0;
    const Volume labels(dims, test::gridMatrix(dims, {1.0, 1.2, 2.0}, 0.0, {0, 0, 1}, true),
                        std::move(voxels));
    for (const double reduction : {0.0, 0.5, 0.9}) {
      SurfaceOptions options;
      options.decimateTargetReduction = reduction;
      const Mesh mesh = SurfaceExtractor::extract(labels, 5, options);
      const TopologyReport report = MeshTopology::analyse(mesh);
      QVERIFY(report.watertight());
      QVERIFY(report.consistentlyOriented());
    }
  }

  void emptyLabelGivesEmptyMesh() {
    const glm::ivec3 dims(10, 10, 10);
    const Volume labels = test::labelVolume(dims, glm::dmat4(1.0), {});
    QCOMPARE(SurfaceExtractor::extract(labels, 1).triangleCount(), std::size_t{0});
    QVERIFY(SurfaceExtractor::labelBox(labels, 1).empty());
  }

  void singleVoxelAtTheBorderIsClosed() {
    const glm::ivec3 dims(4, 4, 4);
    std::vector<std::int16_t> voxels(64, 0);
    voxels[0] = 1;  // corner voxel: the padding closes it
    const Volume labels(dims, glm::dmat4(1.0), std::move(voxels));
    const Mesh mesh = SurfaceExtractor::extract(labels, 0);
    verifyClosedOutward(mesh);
  }

  // The demo case size: 512 x 512 x 20 with dozens of labels must take seconds, not minutes
  // (a guard against a complexity blow-up; the speed itself is measured in bench/).
  void manyLabelsOnALargeGridAreFast() {
#if defined(__SANITIZE_ADDRESS__)
    // ASan and UBSan at -O1, with the other core busy, are several times slower.
    constexpr double kSecondsAllowed = 240.0;
#else
    constexpr double kSecondsAllowed = 30.0;
#endif
    const glm::ivec3 dims(512, 512, 20);
    const glm::dmat4 matrix = test::gridMatrix(dims, {0.977, 0.977, 2.0}, 0.0, {0, 0, 1}, false);
    std::vector<Ellipsoid> shapes;
    std::mt19937 random(7);
    std::uniform_real_distribution<double> position(-200.0, 200.0);
    std::uniform_real_distribution<double> size(8.0, 40.0);
    for (int label = 1; label <= 40; ++label) {
      shapes.push_back(
          {{position(random), position(random), 0.0}, {size(random), size(random), 15.0}, label});
    }
    const Volume labels = test::labelVolume(dims, matrix, shapes);
    const auto start = std::chrono::steady_clock::now();
    std::size_t triangles = 0;
    for (int label = 1; label <= 40; ++label) {
      const Mesh mesh = SurfaceExtractor::extract(labels, label);
      triangles += mesh.triangleCount();
      if (mesh.triangleCount() > 0) QVERIFY(MeshTopology::analyse(mesh).watertight());
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    qInfo("40 labels on 512x512x20, one thread: %.2f s, %zu triangles", seconds, triangles);
    QVERIFY2(seconds < kSecondsAllowed,
             qPrintable(QString::number(seconds)));  // generous: the machine is shared
  }
};

QTEST_GUILESS_MAIN(SurfaceExtractorTest)
#include "SurfaceExtractorTest.moc"
