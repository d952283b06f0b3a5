// Segmentation import on the real TotalSegmentator data: the per-organ mask folder and the
// label map of the same crop. Each imported mesh must be closed, outward, inside the CT, and
// enclose about the voxel volume of its structure.
#include <QTemporaryDir>
#include <QtTest>
#include <map>

#include "TestData.h"
#include "geometry/MeshTopology.h"
#include "io/segmentation/SegmentationReader.h"
#include "io/volume/VolumeFileReader.h"
#include "model/LoadError.h"

using namespace diaphane;

namespace {

const char* kFolder = "totalseg-abdomen-ct/ct-3mm-crop-masks";

// Patient-space box of the CT's voxel corners.
Bounds volumeBounds(const Volume& volume) {
  Bounds box;
  const glm::dvec3 last = glm::dvec3(volume.dimensions()) - 0.5;
  for (int corner = 0; corner < 8; ++corner) {
    box.extend(volume.toPatient({(corner & 1) ? last.x : -0.5, (corner & 2) ? last.y : -0.5,
                                 (corner & 4) ? last.z : -0.5}));
  }
  return box;
}

double voxelVolume(const std::string& maskPath, int label) {
  Diagnostics diagnostics;
  const Volume mask = VolumeFileReader::read(maskPath, diagnostics);
  std::size_t count = 0;
  for (const auto v : mask.voxels()) count += (label == 0 ? v != 0 : v == label) ? 1U : 0U;
  return static_cast<double>(count) * std::abs(glm::determinant(glm::dmat3(mask.indexToPatient())));
}

const Segment* findSegment(const std::vector<Segment>& segments, const std::string& name) {
  for (const auto& s : segments) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

// Compact organs of 20 cm3 and more (740+ voxels of 27 mm3): 4 % (measured: liver -0.1 %,
// kidneys -0.4 %, vessels up to -3.3 %). Thin structures two or three voxels across (ribs,
// adrenal glands) lose up to about 15 %: the surface through edge midpoints cuts the voxel
// corners, which smoothing then rounds. Under 1 cm3 a structure is no shape any more: only
// "closed and not inside out" is checked there.
double volumeTolerance(double voxelVolume) {
  if (voxelVolume >= 20000.0) return 0.04;
  if (voxelVolume >= 1000.0) return 0.16;
  return 1.0;
}

bool sameColor(const glm::vec3& a, int r, int g, int b) {
  return glm::length(a - glm::vec3(float(r), float(g), float(b)) / 255.0F) < 1e-6F;
}

}  // namespace

class SegmentationReaderTest : public QObject {
  Q_OBJECT

  std::vector<Segment> maskSegments_;
  Diagnostics maskDiagnostics_;

 private slots:
  void initTestCase() {
    if (test::sharedDataRoot().isEmpty()) return;
    maskSegments_ = SegmentationReader::read(test::sharedPath(kFolder), maskDiagnostics_);
  }

  void maskFolderGivesNamedColouredSegments() {
    DIAPHANE_REQUIRE_SHARED_DATA();
    qInfo("%zu non-empty masks of 117", maskSegments_.size());
    QVERIFY(maskSegments_.size() > 5);
    QVERIFY(maskSegments_.size() < 117);
    std::size_t empty = 0;
    for (const auto& d : maskDiagnostics_.items()) {
      if (d.code == DiagnosticCode::SegmentEmpty) {
        ++empty;
        QCOMPARE(d.severity, Severity::Info);
      }
    }
    QCOMPARE(empty + maskSegments_.size(), std::size_t{117});  // statistics.json is no mask
    const Segment* liver = findSegment(maskSegments_, "Liver");
    const Segment* spleen = findSegment(maskSegments_, "Spleen");
    QVERIFY(liver != nullptr && spleen != nullptr);
    QVERIFY(sameColor(liver->defaultColor, 221, 130, 101));
    QVERIFY(sameColor(spleen->defaultColor, 157, 108, 162));
    QCOMPARE(liver->terminologyCode, std::string("SCT:10200004"));
    QCOMPARE(liver->source.kind, SegmentSourceKind::MaskFile);
    QVERIFY(liver->source.path.ends_with("liver.nii.gz"));
  }

  void maskMeshesAreClosedInsideTheCtWithTheVoxelVolume() {
    DIAPHANE_REQUIRE_SHARED_DATA();
    Diagnostics diagnostics;
    const Bounds ct = volumeBounds(VolumeFileReader::read(
        test::sharedPath("totalseg-abdomen-ct/ct-3mm-crop.nii.gz"), diagnostics));
    std::string failures;
    for (const Segment& segment : maskSegments_) {
      QVERIFY(segment.mesh != nullptr);
      const Mesh& mesh = *segment.mesh;
      const TopologyReport topology = MeshTopology::analyse(mesh);
      QVERIFY2(topology.watertight() && topology.consistentlyOriented(), segment.name.c_str());
      QVERIFY2(mesh.signedVolume() > 0.0, segment.name.c_str());
      // The surface of a voxel on the CT border lies on the CT's outer face; smoothing may bulge
      // it out by a fraction of a voxel (3 mm here), never more.
      const Bounds box = mesh.bounds();
      double outside = 0.0;
      for (int axis = 0; axis < 3; ++axis) {
        outside = std::max({outside, ct.min[axis] - box.min[axis], box.max[axis] - ct.max[axis]});
      }
      QVERIFY2(
          outside < 1.0,
          qPrintable(QString("%1: %2 mm outside the CT").arg(segment.name.c_str()).arg(outside)));
      const double voxels = voxelVolume(segment.source.path, 0);
      const double error = std::abs(mesh.signedVolume() - voxels) / voxels;
      qInfo("%-28s voxel volume %9.0f mm3, mesh %9.0f mm3 (%+.2f %%), %zu triangles",
            segment.name.c_str(), voxels, mesh.signedVolume(),
            100.0 * (mesh.signedVolume() / voxels - 1.0), mesh.triangleCount());
      if (error > volumeTolerance(voxels)) failures += segment.name + " ";
    }
    QVERIFY2(failures.empty(), failures.c_str());
  }

  void labelMapGivesTheSameStructures() {
    DIAPHANE_REQUIRE_SHARED_DATA();
    const std::string path = test::sharedPath("totalseg-abdomen-ct/ct-3mm-crop-labels.nii.gz");
    Diagnostics diagnostics;
    const std::vector<Segment> segments = SegmentationReader::read(path, diagnostics);
    qInfo("%zu labels in the label map", segments.size());
    QVERIFY(!segments.empty());
    std::size_t compared = 0;
    std::string failures;
    for (const Segment& segment : segments) {
      QCOMPARE(segment.source.kind, SegmentSourceKind::LabelMap);
      QVERIFY(MeshTopology::analyse(*segment.mesh).watertight());
      QVERIFY(segment.name.find("Label ") != 0);  // TotalSegmentator names were recognised
      const double voxels = voxelVolume(path, segment.source.label);
      const double volume = segment.mesh->signedVolume();
      qInfo("%-28s label voxels %9.0f mesh %9.0f (%+.2f %%)", segment.name.c_str(), voxels, volume,
            100 * (volume / voxels - 1));
      if (std::abs(volume - voxels) / voxels > volumeTolerance(voxels))
        failures += segment.name + " ";
      const Segment* mask = findSegment(maskSegments_, segment.name);
      if (mask == nullptr) continue;
      ++compared;
      const double ratio = volume / mask->mesh->signedVolume();
      qInfo("%-28s label map %9.0f mm3, mask %9.0f mm3, ratio %.3f", segment.name.c_str(), volume,
            mask->mesh->signedVolume(), ratio);
      QCOMPARE(segment.defaultColor, mask->defaultColor);
      if (voxels > 20000.0) QVERIFY2(ratio > 0.8 && ratio < 1.25, segment.name.c_str());
    }
    QVERIFY2(failures.empty(), failures.c_str());
    QVERIFY(compared > 5);
    QVERIFY(findSegment(segments, "Liver") != nullptr);
  }

  void cancellingStopsTheImport() {
    DIAPHANE_REQUIRE_SHARED_DATA();
    Diagnostics diagnostics;
    LoadOptions options;
    options.progress = [](double) { return false; };
    try {
      (void)SegmentationReader::read(test::sharedPath(kFolder), diagnostics, options);
      QFAIL("not cancelled");
    } catch (const LoadError& error) {
      QCOMPARE(error.diagnostic().code, DiagnosticCode::Cancelled);
    }
  }

  void sidecarNamesAndPlainLabels() {
    // A 2-label volume written as a MetaImage (our own reader) with a sidecar naming label 7.
    QTemporaryDir dir;
    const std::string stem = dir.filePath("case-seg").toStdString();
    {
      QFile header(QString::fromStdString(stem + ".mhd"));
      QVERIFY(header.open(QIODevice::WriteOnly));
      header.write(
          "ObjectType = Image\nNDims = 3\nDimSize = 8 8 8\nElementSpacing = 1 1 1\n"
          "ElementType = MET_SHORT\nElementDataFile = case-seg.raw\n");
      QFile raw(QString::fromStdString(stem + ".raw"));
      QVERIFY(raw.open(QIODevice::WriteOnly));
      std::vector<std::int16_t> voxels(512, 0);
      for (int k = 2; k < 6; ++k)
        for (int j = 2; j < 6; ++j) {
          voxels[static_cast<std::size_t>(1 + 8 * (j + 8 * k))] = 7;
          voxels[static_cast<std::size_t>(5 + 8 * (j + 8 * k))] = 300;
        }
      raw.write(reinterpret_cast<const char*>(voxels.data()), 1024);
      QFile sidecar(QString::fromStdString(stem + ".json"));
      QVERIFY(sidecar.open(QIODevice::WriteOnly));
      sidecar.write(R"({"7": "left_lobe"})");
    }
    Diagnostics diagnostics;
    const auto segments = SegmentationReader::read(stem + ".mhd", diagnostics);
    QCOMPARE(segments.size(), std::size_t{2});
    QCOMPARE(segments[0].name, std::string("Left lobe"));
    QCOMPARE(segments[1].name, std::string("Label 300"));
    QVERIFY(segments[0].defaultColor != segments[1].defaultColor);
    QVERIFY(MeshTopology::analyse(*segments[1].mesh).watertight());
  }

  void recognisesSegmentationPaths() {
    DIAPHANE_REQUIRE_SHARED_DATA();
    QVERIFY(SegmentationReader::looksLikeSegmentation(test::sharedPath(kFolder)));
    QVERIFY(SegmentationReader::looksLikeSegmentation(
        test::sharedPath("totalseg-abdomen-ct/ct-3mm-crop-labels.nii.gz")));
    QVERIFY(!SegmentationReader::looksLikeSegmentation(
        test::sharedPath("totalseg-abdomen-ct/ct-3mm-crop.nii.gz")));
    QVERIFY(SegmentationReader::looksLikeSegmentation("/x/heart.seg.nrrd"));
    QCOMPARE(SegmentationReader::structureName("/x/kidney_left.nii.gz"),
             std::string("kidney_left"));
    QCOMPARE(SegmentationReader::structureName("/x/heart.seg.nrrd"), std::string("heart"));
  }

  void missingPathIsALoadError() {
    Diagnostics diagnostics;
    QVERIFY_THROWS_EXCEPTION(LoadError,
                             SegmentationReader::read("/nonexistent/seg.nii.gz", diagnostics));
  }
};

QTEST_GUILESS_MAIN(SegmentationReaderTest)
#include "SegmentationReaderTest.moc"
