// Synthetic CT series written as real DICOM files through DCMTK, read back by DicomSeriesReader:
// geometry must match the written positions and orientation to 1e-6 mm, values exactly.
#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcuid.h>

#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <cstdio>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "io/dicom/DicomSeriesReader.h"
#include "model/LoadError.h"
#include "util/UidLabel.h"

using namespace diaphane;

namespace {

struct SeriesSpec {
  int rows = 4;
  int columns = 5;
  glm::dvec3 rowCosine{1.0, 0.0, 0.0};
  glm::dvec3 columnCosine{0.0, 1.0, 0.0};
  double rowSpacing = 0.8;     // PixelSpacing[0]
  double columnSpacing = 0.6;  // PixelSpacing[1]
  int bitsStored = 16;
  int pixelRepresentation = 1;
  double slope = 1.0;
  double intercept = -1024.0;
  std::string charset;  // SpecificCharacterSet, empty for none
  std::string patientName = "Synthetic^Phantom";
  std::string studyUid = "1.2.826.0.1.3680043.10.1001";
  std::string seriesUid = "1.2.826.0.1.3680043.10.1001.1";
};

// Stored value of voxel (i, j) of slice `slice` before rescale.
int storedValue(int i, int j, int slice) { return 100 * slice + 10 * j + i - 50; }

std::string numbers(std::initializer_list<double> values) {
  std::string text;
  for (const double value : values) {
    char item[40];
    std::snprintf(item, sizeof item, "%.16g", value);
    if (!text.empty()) text += "\\";
    text += item;
  }
  return text;
}

void putCommon(DcmDataset& ds, const SeriesSpec& spec, const char* sopClass) {
  char uid[100];
  ds.putAndInsertString(DCM_SOPClassUID, sopClass);
  ds.putAndInsertString(DCM_SOPInstanceUID,
                        dcmGenerateUniqueIdentifier(uid, SITE_INSTANCE_UID_ROOT));
  ds.putAndInsertString(DCM_StudyInstanceUID, spec.studyUid.c_str());
  ds.putAndInsertString(DCM_SeriesInstanceUID, spec.seriesUid.c_str());
  if (!spec.charset.empty()) ds.putAndInsertString(DCM_SpecificCharacterSet, spec.charset.c_str());
  ds.putAndInsertString(DCM_PatientName, spec.patientName.c_str());
  ds.putAndInsertString(DCM_Modality, "CT");
  ds.putAndInsertString(DCM_Manufacturer, "Diaphane test");
  ds.putAndInsertUint16(DCM_Rows, static_cast<Uint16>(spec.rows));
  ds.putAndInsertUint16(DCM_Columns, static_cast<Uint16>(spec.columns));
  ds.putAndInsertUint16(DCM_SamplesPerPixel, 1);
  ds.putAndInsertString(DCM_PhotometricInterpretation, "MONOCHROME2");
  ds.putAndInsertUint16(DCM_BitsAllocated, 16);
  ds.putAndInsertUint16(DCM_BitsStored, static_cast<Uint16>(spec.bitsStored));
  ds.putAndInsertUint16(DCM_HighBit, static_cast<Uint16>(spec.bitsStored - 1));
  ds.putAndInsertUint16(DCM_PixelRepresentation, static_cast<Uint16>(spec.pixelRepresentation));
}

// Bit pattern of `value` in BitsStored bits, with garbage above them that readers must mask.
Uint16 pattern(int value, const SeriesSpec& spec) {
  const auto mask = static_cast<unsigned>((1U << spec.bitsStored) - 1U);
  unsigned bits = static_cast<unsigned>(value) & mask;
  if (spec.bitsStored < 16) bits |= 0xA000U & ~mask;
  return static_cast<Uint16>(bits);
}

std::vector<Uint16> slicePixels(const SeriesSpec& spec, int slice) {
  std::vector<Uint16> pixels;
  for (int j = 0; j < spec.rows; ++j) {
    for (int i = 0; i < spec.columns; ++i)
      pixels.push_back(pattern(storedValue(i, j, slice), spec));
  }
  return pixels;
}

// Writes one CT Image Storage file; `slice` selects the pixel pattern.
void writeSlice(const QString& path, const SeriesSpec& spec, const glm::dvec3& position, int slice,
                int instanceNumber) {
  DcmFileFormat file;
  DcmDataset& ds = *file.getDataset();
  putCommon(ds, spec, UID_CTImageStorage);
  ds.putAndInsertString(DCM_InstanceNumber, std::to_string(instanceNumber).c_str());
  ds.putAndInsertString(DCM_ImagePositionPatient,
                        numbers({position.x, position.y, position.z}).c_str());
  const glm::dvec3& r = spec.rowCosine;
  const glm::dvec3& c = spec.columnCosine;
  ds.putAndInsertString(DCM_ImageOrientationPatient,
                        numbers({r.x, r.y, r.z, c.x, c.y, c.z}).c_str());
  ds.putAndInsertString(DCM_PixelSpacing, numbers({spec.rowSpacing, spec.columnSpacing}).c_str());
  ds.putAndInsertString(DCM_SliceThickness, "99");  // deliberately wrong: spacing comes from IPP
  ds.putAndInsertString(DCM_RescaleSlope, numbers({spec.slope}).c_str());
  ds.putAndInsertString(DCM_RescaleIntercept, numbers({spec.intercept}).c_str());
  const auto pixels = slicePixels(spec, slice);
  ds.putAndInsertUint16Array(DCM_PixelData, pixels.data(),
                             static_cast<unsigned long>(pixels.size()));
  QVERIFY(file.saveFile(path.toStdString().c_str(), EXS_LittleEndianExplicit).good());
}

// Writes slices at `positions`, with file names and InstanceNumbers in a scrambled order.
void writeSeries(const QString& folder, const SeriesSpec& spec,
                 const std::vector<glm::dvec3>& positions, const QString& prefix = "x") {
  const int count = static_cast<int>(positions.size());
  for (int k = 0; k < count; ++k) {
    const int scrambled = (k * 7 + 3) % 101;
    writeSlice(QStringLiteral("%1/%2%3.dcm").arg(folder, prefix).arg(scrambled), spec,
               positions[static_cast<std::size_t>(k)], k, (count - k) * 13 % 17);
  }
}

bool matrixClose(const glm::dmat4& a, const glm::dmat4& b, double tolerance = 1e-6) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (std::abs(a[c][r] - b[c][r]) > tolerance) return false;
    }
  }
  return true;
}

glm::dmat4 expectedMatrix(const SeriesSpec& spec, const glm::dvec3& step,
                          const glm::dvec3& origin) {
  glm::dmat4 m(1.0);
  m[0] = glm::dvec4(spec.rowCosine * spec.columnSpacing, 0.0);
  m[1] = glm::dvec4(spec.columnCosine * spec.rowSpacing, 0.0);
  m[2] = glm::dvec4(step, 0.0);
  m[3] = glm::dvec4(origin, 1.0);
  return m;
}

std::int16_t expectedValue(const SeriesSpec& spec, int i, int j, int slice) {
  return static_cast<std::int16_t>(
      std::lround(spec.slope * storedValue(i, j, slice) + spec.intercept));
}

void verifyValues(const Volume& volume, const SeriesSpec& spec) {
  for (int k = 0; k < volume.dimensions().z; ++k) {
    for (int j = 0; j < spec.rows; ++j) {
      for (int i = 0; i < spec.columns; ++i) {
        if (volume.at(i, j, k) != expectedValue(spec, i, j, k)) {
          QFAIL(qPrintable(QStringLiteral("voxel %1,%2,%3 is %4, expected %5")
                               .arg(i)
                               .arg(j)
                               .arg(k)
                               .arg(volume.at(i, j, k))
                               .arg(expectedValue(spec, i, j, k))));
        }
      }
    }
  }
}

DiagnosticCode errorCode(const std::string& path) {
  Diagnostics diagnostics;
  try {
    (void)DicomSeriesReader().read(path, "", diagnostics);
  } catch (const LoadError& error) {
    return error.diagnostic().code;
  }
  return DiagnosticCode::Cancelled;  // "no error" marker for the tests below
}

}  // namespace

class DicomSyntheticSeriesTest : public QObject {
  Q_OBJECT
 private slots:
  void obliqueAnisotropicShuffledSeries() {
    QTemporaryDir dir;
    SeriesSpec spec;
    // Rotated 30 degrees about z, then tilted 20 degrees about the row direction.
    const double a = glm::radians(30.0);
    const double b = glm::radians(20.0);
    spec.rowCosine = glm::dvec3(std::cos(a), std::sin(a), 0.0);
    spec.columnCosine =
        glm::dvec3(-std::sin(a) * std::cos(b), std::cos(a) * std::cos(b), std::sin(b));
    spec.rowSpacing = 0.7;
    spec.columnSpacing = 1.3;
    const glm::dvec3 normal = glm::cross(spec.rowCosine, spec.columnCosine);
    const glm::dvec3 origin(-12.5, 30.25, 101.0);
    std::vector<glm::dvec3> positions;
    for (int k = 0; k < 6; ++k) positions.push_back(origin + 2.5 * k * normal);
    writeSeries(dir.path(), spec, positions);

    Diagnostics diagnostics;
    const Volume volume = DicomSeriesReader().read(dir.path().toStdString(), "", diagnostics);
    QCOMPARE(volume.dimensions(), glm::ivec3(5, 4, 6));
    QVERIFY(matrixClose(volume.indexToPatient(), expectedMatrix(spec, 2.5 * normal, origin)));
    verifyValues(volume, spec);
    QVERIFY(!diagnostics.has(DiagnosticCode::GantryTilt));
    QVERIFY(!diagnostics.has(DiagnosticCode::UnevenSliceSpacing));
    QCOMPARE(volume.info.modality, std::string("CT"));
    QCOMPARE(volume.info.valueUnit, std::string("HU"));
    QCOMPARE(volume.info.sourceFormat, std::string("DICOM"));
    QCOMPARE(volume.info.fileCount, 6);
    QCOMPARE(volume.info.transferSyntax, std::string("1.2.840.10008.1.2.1"));
    QCOMPARE(volume.info.seriesInstanceUid, spec.seriesUid);
  }

  void gantryTiltKeepsShearedMatrix() {
    QTemporaryDir dir;
    SeriesSpec spec;
    const double tilt = glm::radians(15.0);
    const glm::dvec3 step(0.0, 3.0 * std::tan(tilt), 3.0);
    std::vector<glm::dvec3> positions;
    for (int k = 4; k >= 0; --k) positions.push_back(glm::dvec3(1.0, 2.0, 3.0) + double(k) * step);
    writeSeries(dir.path(), spec, positions);
    Diagnostics diagnostics;
    const Volume volume = DicomSeriesReader().read(dir.path().toStdString(), "", diagnostics);
    QVERIFY(matrixClose(volume.indexToPatient(), expectedMatrix(spec, step, glm::dvec3(1, 2, 3))));
    QVERIFY(diagnostics.has(DiagnosticCode::GantryTilt));
    for (const auto& d : diagnostics.items()) {
      if (d.code != DiagnosticCode::GantryTilt) continue;
      QVERIFY(std::abs(std::stod(d.param("degrees")) - 15.0) < 0.01);
      QVERIFY2(describe(d).find("gantry tilt of 15 degrees") != std::string::npos,
               describe(d).c_str());
    }
    // Written in reverse order: slice k of the volume is the file written as slice 4 - k.
    QCOMPARE(volume.at(0, 0, 0), expectedValue(spec, 0, 0, 4));
    QCOMPARE(volume.at(2, 3, 4), expectedValue(spec, 2, 3, 0));
  }

  void unevenSpacingIsResampled() {
    QTemporaryDir dir;
    SeriesSpec spec;
    spec.intercept = 0.0;
    const std::vector<double> z{0.0, 2.0, 4.0, 5.0, 6.0};
    std::vector<glm::dvec3> positions;
    for (const double value : z) positions.push_back(glm::dvec3(0.0, 0.0, value));
    writeSeries(dir.path(), spec, positions);
    Diagnostics diagnostics;
    const Volume volume = DicomSeriesReader().read(dir.path().toStdString(), "", diagnostics);
    QVERIFY(diagnostics.has(DiagnosticCode::UnevenSliceSpacing));
    QCOMPARE(volume.dimensions().z, 7);
    QVERIFY(matrixClose(volume.indexToPatient(),
                        expectedMatrix(spec, glm::dvec3(0, 0, 1), glm::dvec3(0.0))));
    // Slice at z = 1 lies halfway between written slices 0 and 1, z = 3 between 1 and 2.
    const auto value = [&](int i, int j, double slice) {
      return static_cast<std::int16_t>(std::lround(100.0 * slice + 10 * j + i - 50));
    };
    const double writtenAt[] = {0.0, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0};
    for (int k = 0; k < 7; ++k) QCOMPARE(volume.at(3, 2, k), value(3, 2, writtenAt[k]));
  }

  void missingSliceIsReportedAndFilled() {
    QTemporaryDir dir;
    SeriesSpec spec;
    std::vector<glm::dvec3> positions;
    for (const double value : {0.0, 2.0, 4.0, 8.0, 10.0})
      positions.push_back(glm::dvec3(0, 0, value));
    writeSeries(dir.path(), spec, positions);
    Diagnostics diagnostics;
    const Volume volume = DicomSeriesReader().read(dir.path().toStdString(), "", diagnostics);
    QVERIFY(diagnostics.has(DiagnosticCode::MissingSlices));
    for (const auto& d : diagnostics.items()) {
      if (d.code != DiagnosticCode::MissingSlices) continue;
      // The first missing slice would lie at z = 6, between the written 4 and 8.
      QVERIFY2(describe(d).find("1 slice(s) appear to be missing near 6 mm") != std::string::npos,
               describe(d).c_str());
    }
    QCOMPARE(volume.dimensions().z, 6);
    QVERIFY(matrixClose(volume.indexToPatient(),
                        expectedMatrix(spec, glm::dvec3(0, 0, 2), glm::dvec3(0.0))));
    // z = 6 is interpolated between written slices 2 and 3 (z = 4 and 8).
    QCOMPARE(volume.at(1, 1, 3),
             static_cast<std::int16_t>(std::lround(
                 0.5 * (storedValue(1, 1, 2) + storedValue(1, 1, 3)) + spec.intercept)));
    QCOMPARE(volume.at(1, 1, 4), expectedValue(spec, 1, 1, 3));
  }

  void duplicatePositionsAreRejected() {
    QTemporaryDir dir;
    SeriesSpec spec;
    writeSeries(dir.path(), spec, {glm::dvec3(0, 0, 0), glm::dvec3(0, 0, 1), glm::dvec3(0, 0, 1)});
    QCOMPARE(errorCode(dir.path().toStdString()), DiagnosticCode::DuplicateSlicePosition);
  }

  void changingGeometrySplitsSeries() {
    QTemporaryDir dir;
    SeriesSpec spec;
    writeSeries(dir.path(), spec, {glm::dvec3(0, 0, 0), glm::dvec3(0, 0, 1), glm::dvec3(0, 0, 2)},
                "a");
    SeriesSpec smaller = spec;
    smaller.rows = 3;
    smaller.columns = 3;
    writeSeries(dir.path(), smaller, {glm::dvec3(0, 0, 5), glm::dvec3(0, 0, 6)}, "b");
    Diagnostics diagnostics;
    const DicomSeriesReader reader;
    const auto entries = reader.scan(dir.path().toStdString(), diagnostics);
    QCOMPARE(entries.size(), std::size_t{2});
    QVERIFY(diagnostics.has(DiagnosticCode::SeriesSplit));
    QCOMPARE(entries[0].key, spec.seriesUid);
    QCOMPARE(entries[1].key, spec.seriesUid + "#2");
    QCOMPARE(entries[0].dimensions, glm::ivec3(5, 4, 3));
    QCOMPARE(entries[1].dimensions, glm::ivec3(3, 3, 2));
    QCOMPARE(entries[1].fileCount, 2);
    const Volume second = reader.read(dir.path().toStdString(), entries[1].key, diagnostics);
    QCOMPARE(second.dimensions(), glm::ivec3(3, 3, 2));
    QCOMPARE(second.at(2, 2, 1), expectedValue(smaller, 2, 2, 1));
    Diagnostics chooseLargest;
    const Volume largest = reader.read(dir.path().toStdString(), "", chooseLargest);
    QCOMPARE(largest.dimensions().z, 3);
    QVERIFY(chooseLargest.has(DiagnosticCode::MultipleSeries));
  }

  void bitsStored12SignedWithRescale() {
    QTemporaryDir dir;
    SeriesSpec spec;
    spec.bitsStored = 12;
    spec.slope = 2.0;
    spec.intercept = -7.0;
    spec.rows = 3;
    spec.columns = 40;  // storedValue reaches -50 .. +89 per slice: negative values included
    writeSeries(dir.path(), spec, {glm::dvec3(0, 0, 0), glm::dvec3(0, 0, 1.25)});
    Diagnostics diagnostics;
    const Volume volume = DicomSeriesReader().read(dir.path().toStdString(), "", diagnostics);
    verifyValues(volume, spec);
    QCOMPARE(volume.at(0, 0, 0), static_cast<std::int16_t>(2 * -50 - 7));
  }

  void unsignedRescaleOutsideInt16IsClamped() {
    QTemporaryDir dir;
    SeriesSpec spec;
    spec.pixelRepresentation = 0;
    spec.slope = 0.5;
    spec.intercept = 40000.0;  // every value ends above 32767
    writeSeries(dir.path(), spec, {glm::dvec3(0, 0, 0)});
    Diagnostics diagnostics;
    const Volume volume = DicomSeriesReader().read(dir.path().toStdString(), "", diagnostics);
    QVERIFY(diagnostics.has(DiagnosticCode::ValuesClamped));
    QCOMPARE(volume.at(4, 3, 0), std::int16_t{32767});
  }

  void monochromeFractionalRescale() {
    QTemporaryDir dir;
    SeriesSpec spec;
    spec.pixelRepresentation = 0;
    spec.slope = 0.25;
    spec.intercept = 100.0;
    writeSeries(dir.path(), spec, {glm::dvec3(0, 0, 0), glm::dvec3(0, 0, 1)});
    Diagnostics diagnostics;
    const Volume volume = DicomSeriesReader().read(dir.path().toStdString(), "", diagnostics);
    // Unsigned: -50 is stored as 65486, so 0.25 * 65486 + 100 = 16471.5 -> 16472.
    QCOMPARE(volume.at(0, 0, 0), std::int16_t{16472});
    QCOMPARE(volume.at(4, 3, 1),
             static_cast<std::int16_t>(std::lround(0.25 * storedValue(4, 3, 1) + 100)));
  }

  void latin1PatientNameBecomesUtf8() {
    QTemporaryDir dir;
    SeriesSpec spec;
    spec.charset = "ISO_IR 100";
    spec.patientName = "M\xFCller^J\xF6rg";
    writeSeries(dir.path(), spec, {glm::dvec3(0, 0, 0)});
    Diagnostics diagnostics;
    const Volume volume = DicomSeriesReader().read(dir.path().toStdString(), "", diagnostics);
    // QVERIFY rather than QCOMPARE: patient names are never printed.
    QVERIFY(volume.info.patientName == "M\xC3\xBCller^J\xC3\xB6rg");
  }

  void utf8PatientNameIsKept() {
    QTemporaryDir dir;
    SeriesSpec spec;
    spec.charset = "ISO_IR 192";
    spec.patientName = "\xE5\xB1\xB1\xE7\x94\xB0^\xC3\x85se";
    writeSeries(dir.path(), spec, {glm::dvec3(0, 0, 0)});
    Diagnostics diagnostics;
    const Volume volume = DicomSeriesReader().read(dir.path().toStdString(), "", diagnostics);
    QVERIFY(volume.info.patientName == spec.patientName);
    QVERIFY(!diagnostics.has(DiagnosticCode::CharacterSetConverted));
  }

  void enhancedMultiFrameUsesFunctionalGroups() {
    QTemporaryDir dir;
    SeriesSpec spec;
    spec.rowCosine = glm::dvec3(0.0, 1.0, 0.0);  // sagittal
    spec.columnCosine = glm::dvec3(0.0, 0.0, -1.0);
    const glm::dvec3 normal = glm::cross(spec.rowCosine, spec.columnCosine);  // (-1, 0, 0)
    DcmFileFormat file;
    DcmDataset& ds = *file.getDataset();
    putCommon(ds, spec, UID_EnhancedCTImageStorage);
    ds.putAndInsertString(DCM_NumberOfFrames, "3");
    DcmItem* shared = nullptr;
    QVERIFY(ds.findOrCreateSequenceItem(DCM_SharedFunctionalGroupsSequence, shared, -2).good());
    DcmItem* item = nullptr;
    shared->findOrCreateSequenceItem(DCM_PixelMeasuresSequence, item, -2);
    item->putAndInsertString(DCM_PixelSpacing,
                             numbers({spec.rowSpacing, spec.columnSpacing}).c_str());
    item->putAndInsertString(DCM_SliceThickness, "7");
    shared->findOrCreateSequenceItem(DCM_PlaneOrientationSequence, item, -2);
    const glm::dvec3& r = spec.rowCosine;
    const glm::dvec3& c = spec.columnCosine;
    item->putAndInsertString(DCM_ImageOrientationPatient,
                             numbers({r.x, r.y, r.z, c.x, c.y, c.z}).c_str());
    shared->findOrCreateSequenceItem(DCM_PixelValueTransformationSequence, item, -2);
    item->putAndInsertString(DCM_RescaleSlope, "1");
    item->putAndInsertString(DCM_RescaleIntercept, numbers({spec.intercept}).c_str());
    // Frames stored out of order: frame f holds pixel pattern f at distance order[f] * 1.5.
    const int order[] = {2, 0, 1};
    const glm::dvec3 origin(10.0, -20.0, 30.0);
    std::vector<Uint16> pixels;
    for (int f = 0; f < 3; ++f) {
      DcmItem* perFrame = nullptr;
      ds.findOrCreateSequenceItem(DCM_PerFrameFunctionalGroupsSequence, perFrame, -2);
      perFrame->findOrCreateSequenceItem(DCM_PlanePositionSequence, item, -2);
      const glm::dvec3 p = origin + 1.5 * order[f] * normal;
      item->putAndInsertString(DCM_ImagePositionPatient, numbers({p.x, p.y, p.z}).c_str());
      const auto slice = slicePixels(spec, f);
      pixels.insert(pixels.end(), slice.begin(), slice.end());
    }
    ds.putAndInsertUint16Array(DCM_PixelData, pixels.data(),
                               static_cast<unsigned long>(pixels.size()));
    const QString path = dir.filePath("enhanced.dcm");
    QVERIFY(file.saveFile(path.toStdString().c_str(), EXS_LittleEndianExplicit).good());

    Diagnostics diagnostics;
    const Volume volume = DicomSeriesReader().read(path.toStdString(), "", diagnostics);
    QCOMPARE(volume.dimensions(), glm::ivec3(5, 4, 3));
    QVERIFY(matrixClose(volume.indexToPatient(), expectedMatrix(spec, 1.5 * normal, origin)));
    QCOMPARE(volume.at(1, 2, 0), expectedValue(spec, 1, 2, 1));  // frame 1 is nearest
    QCOMPARE(volume.at(1, 2, 1), expectedValue(spec, 1, 2, 2));
    QCOMPARE(volume.at(1, 2, 2), expectedValue(spec, 1, 2, 0));
    QCOMPARE(volume.info.fileCount, 1);
  }

  void badAndNonImageFilesAreSkipped() {
    QTemporaryDir dir;
    SeriesSpec spec;
    writeSeries(dir.path(), spec, {glm::dvec3(0, 0, 0), glm::dvec3(0, 0, 1)});
    // A structured report: DICOM, but no image.
    DcmFileFormat report;
    report.getDataset()->putAndInsertString(DCM_SOPClassUID, UID_BasicTextSRStorage);
    report.getDataset()->putAndInsertString(DCM_Modality, "SR");
    QVERIFY(
        report.saveFile(dir.filePath("report.dcm").toStdString().c_str(), EXS_LittleEndianExplicit)
            .good());
    // A damaged file: a DICM preamble followed by garbage.
    QFile broken(dir.filePath("broken.dcm"));
    QVERIFY(broken.open(QIODevice::WriteOnly));
    broken.write(QByteArray(128, '\0') + "DICM" + QByteArray(300, '\x7f'));
    broken.close();
    Diagnostics diagnostics;
    const Volume volume = DicomSeriesReader().read(dir.path().toStdString(), "", diagnostics);
    QCOMPARE(volume.dimensions().z, 2);
    int skipped = 0;
    for (const auto& d : diagnostics.items())
      skipped += d.code == DiagnosticCode::FileSkipped ? 1 : 0;
    QCOMPARE(skipped, 2);
  }

  // A case file names its series; when the folder no longer holds it, the error says so, with
  // the series' hashed label (never the UID itself) and how many series the folder does hold.
  void aMissingSeriesIsNamed() {
    QTemporaryDir dir;
    const SeriesSpec spec;
    writeSeries(dir.path(), spec, {{0.0, 0.0, 0.0}, {0.0, 0.0, 2.0}, {0.0, 0.0, 4.0}});
    const std::string missing = "1.2.826.0.1.3680043.10.1001.99";
    Diagnostics diagnostics;
    try {
      (void)DicomSeriesReader().read(dir.path().toStdString(), missing, diagnostics);
      QFAIL("no error");
    } catch (const LoadError& error) {
      QCOMPARE(error.diagnostic().code, DiagnosticCode::SeriesNotFound);
      const std::string message = error.what();
      QVERIFY2(message.find(UidLabel::of(missing)) != std::string::npos, message.c_str());
      QVERIFY2(message.find("among the 1 series") != std::string::npos, message.c_str());
      QVERIFY2(message.find(missing) == std::string::npos, message.c_str());
    }
  }

  void folderWithoutImagesNamesThePath() {
    QTemporaryDir dir;
    QFile text(dir.filePath("notes.txt"));
    QVERIFY(text.open(QIODevice::WriteOnly));
    text.write("not dicom");
    text.close();
    Diagnostics diagnostics;
    try {
      (void)DicomSeriesReader().read(dir.path().toStdString(), "", diagnostics);
      QFAIL("no error");
    } catch (const LoadError& error) {
      QCOMPARE(error.diagnostic().code, DiagnosticCode::NoImageSeries);
      QCOMPARE(error.diagnostic().file, dir.path().toStdString());
    }
  }
};

QTEST_GUILESS_MAIN(DicomSyntheticSeriesTest)
#include "DicomSyntheticSeriesTest.moc"
