// The 20-slice JPEG 2000 lossless abdomen CT must decode to exactly the pixels and geometry of its
// uncompressed twin, and its grid must coincide with the TotalSegmentator label map's NIfTI grid.
#include <QtTest>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "TestData.h"
#include "io/dicom/DicomSeriesReader.h"
#include "io/volume/VolumeFileReader.h"
#include "model/LoadError.h"

using namespace diaphane;

namespace {

Volume readSeries(const char* folder) {
  Diagnostics diagnostics;
  return DicomSeriesReader().read(test::sharedPath(folder), "", diagnostics);
}

bool matrixClose(const glm::dmat4& a, const glm::dmat4& b, double tolerance) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (std::abs(a[c][r] - b[c][r]) > tolerance) return false;
    }
  }
  return true;
}

}  // namespace

class DicomJpeg2000SeriesTest : public QObject {
  Q_OBJECT
 private slots:
  void jpeg2000EqualsExplicitLittleEndianTwin() {
    DIAPHANE_REQUIRE_SHARED_DATA();
    const Volume j2k = readSeries("totalseg-abdomen-ct/ct-dicom-j2k");
    const Volume plain = readSeries("totalseg-abdomen-ct/ct-dicom-explicit-le");
    QCOMPARE(j2k.dimensions(), glm::ivec3(512, 512, 20));
    QCOMPARE(plain.dimensions(), j2k.dimensions());
    QVERIFY(matrixClose(j2k.indexToPatient(), plain.indexToPatient(), 1e-9));
    QVERIFY(std::equal(j2k.voxels().begin(), j2k.voxels().end(), plain.voxels().begin()));
    QCOMPARE(j2k.info.transferSyntax, std::string("1.2.840.10008.1.2.4.90"));
    QCOMPARE(j2k.info.valueUnit, std::string("HU"));
    QCOMPARE(j2k.info.fileCount, 20);
    // Real CT: air near -1000 HU, bone above +500 HU; rules out a wrong sign or rescale.
    const auto [low, high] = j2k.valueRange();
    QVERIFY(low <= -900 && low >= -3024);
    QVERIFY(high >= 500);
    // 2 mm slices from the positions (its SliceThickness is not what is used).
    QVERIFY(std::abs(j2k.spacing().z - 2.0) < 1e-3);
  }

  // The series decodes file by file and stops at the decode time limit: with 1 ms, after the first
  // of its 20 files, naming the file it did not start.
  void decodingStopsAtTheTimeLimit() {
    DIAPHANE_REQUIRE_SHARED_DATA();
    LoadOptions options;
    options.threads = 1;
    options.decodeTimeLimit = std::chrono::milliseconds(1);
    int filesDecoded = 0;
    options.progress = [&filesDecoded](double fraction) {
      if (fraction > 0.2) ++filesDecoded;  // the first 20 % are the header scan
      return true;
    };
    const std::string folder = test::sharedPath("totalseg-abdomen-ct/ct-dicom-j2k");
    Diagnostics diagnostics;
    try {
      (void)DicomSeriesReader(options).read(folder, "", diagnostics);
      QFAIL("the series loaded past its decode time limit");
    } catch (const LoadError& error) {
      QCOMPARE(error.diagnostic().code, DiagnosticCode::DecompressionLimit);
      QVERIFY(error.diagnostic().file.rfind(folder, 0) == 0);
    }
    QCOMPARE(filesDecoded, 1);
  }

  // The NIfTI label map was made from this series; after RAS->LPS its voxel centres must be ours.
  // Its rows run the other way (dcm2niix flips them), so we compare the grids as sets of
  // corner points rather than matrices.
  void geometryMatchesLabelMapNifti() {
    DIAPHANE_REQUIRE_SHARED_DATA();
    const Volume dicom = readSeries("totalseg-abdomen-ct/ct-dicom-j2k");
    Diagnostics diagnostics;
    const Volume labels = VolumeFileReader::read(
        test::sharedPath("totalseg-abdomen-ct/ct-dicom-labels.nii.gz"), diagnostics);
    QCOMPARE(labels.dimensions(), dicom.dimensions());
    const glm::dmat4 toLabelIndex = labels.patientToIndex();
    const glm::ivec3 n = dicom.dimensions() - 1;
    std::set<std::tuple<int, int, int>> corners;
    for (int c = 0; c < 8; ++c) {
      const glm::dvec3 index((c & 1) ? n.x : 0, (c & 2) ? n.y : 0, (c & 4) ? n.z : 0);
      const glm::dvec3 patient = dicom.toPatient(index);
      const glm::dvec3 labelIndex = glm::dvec3(toLabelIndex * glm::dvec4(patient, 1.0));
      for (int axis = 0; axis < 3; ++axis) {
        const double rounded = std::round(labelIndex[axis]);
        QVERIFY2(std::abs(labelIndex[axis] - rounded) < 1e-3, "corner off the label grid");
        QVERIFY(rounded == 0.0 || rounded == n[axis]);
      }
      corners.insert({int(std::lround(labelIndex.x)), int(std::lround(labelIndex.y)),
                      int(std::lround(labelIndex.z))});
    }
    QCOMPARE(corners.size(), std::size_t{8});
    // Hand-checked once from the NIfTI sform (RAS) converted to LPS: the first DICOM voxel.
    const glm::dvec3 first = dicom.toPatient(glm::dvec3(0.0));
    QVERIFY(std::abs(first.x - -249.51171875) < 1e-3);
    QVERIFY(std::abs(first.z - -804.5) < 1e-3);
  }

  void scanListsOneSeries() {
    DIAPHANE_REQUIRE_SHARED_DATA();
    Diagnostics diagnostics;
    const auto entries =
        DicomSeriesReader().scan(test::sharedPath("totalseg-abdomen-ct/ct-dicom-j2k"), diagnostics);
    QCOMPARE(entries.size(), std::size_t{1});
    QCOMPARE(entries[0].fileCount, 20);
    QCOMPARE(entries[0].dimensions, glm::ivec3(512, 512, 20));
    QCOMPARE(entries[0].modality, std::string("CT"));
    // This anonymised export has empty Study/SeriesInstanceUIDs; its files still form one series.
    QVERIFY(entries[0].seriesInstanceUid.empty());
    QCOMPARE(entries[0].key, std::string("unknown-series"));
  }

  void singleFileLoadsAsOneSlice() {
    DIAPHANE_REQUIRE_SHARED_DATA();
    const QDir folder(QString::fromStdString(test::sharedPath("totalseg-abdomen-ct/ct-dicom-j2k")));
    const QString file = folder.filePath(folder.entryList(QDir::Files, QDir::Name).first());
    QVERIFY(DicomSeriesReader::looksLikeDicom(file.toStdString()));
    Diagnostics diagnostics;
    const Volume volume = DicomSeriesReader().read(file.toStdString(), "", diagnostics);
    QCOMPARE(volume.dimensions(), glm::ivec3(512, 512, 1));
  }

  void threadCountDoesNotChangeTheResult() {
    DIAPHANE_REQUIRE_SHARED_DATA();
    LoadOptions oneThread;
    oneThread.threads = 1;
    double lastProgress = 0.0;
    oneThread.progress = [&lastProgress](double fraction) {
      lastProgress = fraction;
      return true;
    };
    Diagnostics diagnostics;
    const Volume single = DicomSeriesReader(oneThread).read(
        test::sharedPath("totalseg-abdomen-ct/ct-dicom-j2k"), "", diagnostics);
    QCOMPARE(lastProgress, 1.0);
    const Volume threaded = readSeries("totalseg-abdomen-ct/ct-dicom-j2k");
    QVERIFY(std::equal(single.voxels().begin(), single.voxels().end(), threaded.voxels().begin()));
  }

  void cancellingStopsTheLoad() {
    DIAPHANE_REQUIRE_SHARED_DATA();
    LoadOptions options;
    options.progress = [](double fraction) { return fraction < 0.5; };
    Diagnostics diagnostics;
    try {
      (void)DicomSeriesReader(options).read(test::sharedPath("totalseg-abdomen-ct/ct-dicom-j2k"),
                                            "", diagnostics);
      QFAIL("not cancelled");
    } catch (const LoadError& error) {
      QCOMPARE(error.diagnostic().code, DiagnosticCode::Cancelled);
    }
  }
};

QTEST_GUILESS_MAIN(DicomJpeg2000SeriesTest)
#include "DicomJpeg2000SeriesTest.moc"
