// Every decoder against an uncompressed reference of the same image: the NEMA WG04 set
// (JPEG lossless, JPEG-LS, JPEG 2000, RLE and their lossy variants) and one MR image in nine
// transfer syntaxes (dcm_qa_ts). (The dcm_qa_ts image is a Siemens mosaic, so its dcm2niix
// NIfTI references are de-mosaiced and not comparable voxel for voxel with one DICOM frame.)
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "TestData.h"
#include "io/dicom/DicomSeriesReader.h"
#include "model/LoadError.h"

using namespace diaphane;

namespace {

const char* const kWg04Images[] = {"CT1", "CT2", "MR1", "MR2", "MR3", "MR4", "NM1", "US1"};

struct Outcome {
  Volume volume;
  bool loaded = false;
  DiagnosticCode error = DiagnosticCode::Malformed;
};

Outcome load(const std::string& path) {
  Outcome outcome;
  Diagnostics diagnostics;
  try {
    outcome.volume = DicomSeriesReader().read(path, "", diagnostics);
    outcome.loaded = true;
  } catch (const LoadError& error) {
    outcome.error = error.diagnostic().code;
  }
  return outcome;
}

std::string wg04(const QString& folder, const QString& file) {
  return test::sharedPath("wg04-compressed/data/WG04/" + folder + "/" + file);
}

struct Difference {
  int max = 0;
  double mean = 0.0;
};

Difference difference(const Volume& a, const Volume& b) {
  Difference result;
  double sum = 0.0;
  for (std::size_t i = 0; i < a.voxelCount(); ++i) {
    const int d = std::abs(int(a.voxels()[i]) - int(b.voxels()[i]));
    result.max = std::max(result.max, d);
    sum += d;
  }
  result.mean = a.voxelCount() > 0 ? sum / double(a.voxelCount()) : 0.0;
  return result;
}

// Compares a compressed variant with its reference; `maxRelative` and `meanRelative` are
// fractions of the reference's value range (0 for lossless).
void compareWithReference(const QString& syntax, double maxRelative, double meanRelative) {
  int compared = 0;
  for (const char* image : kWg04Images) {
    const std::string path = wg04(syntax, QStringLiteral("%1_%2").arg(image, syntax));
    if (!QFileInfo::exists(QString::fromStdString(path))) continue;
    const Outcome reference = load(wg04("REF", QStringLiteral("%1_UNC.dcm").arg(image)));
    const Outcome compressed = load(path);
    const QByteArray name = QByteArray(image) + "_" + syntax.toLatin1();
    if (!reference.loaded) {
      // US1 is RGB: a greyscale workstation refuses it, the same way compressed or not.
      QVERIFY2(!compressed.loaded && compressed.error == reference.error, name);
      QCOMPARE(reference.error, DiagnosticCode::UnsupportedPixelData);
      continue;
    }
    QVERIFY2(compressed.loaded, name);
    QVERIFY2(compressed.volume.dimensions() == reference.volume.dimensions(), name);
    QVERIFY2(compressed.volume.indexToPatient() == reference.volume.indexToPatient(), name);
    const auto [low, high] = reference.volume.valueRange();
    const double range = std::max(1, int(high) - int(low));
    const Difference d = difference(compressed.volume, reference.volume);
    const QByteArray detail = name + " max " + QByteArray::number(d.max) + " mean " +
                              QByteArray::number(d.mean) + " range " + QByteArray::number(range);
    QVERIFY2(d.max <= maxRelative * range, detail);
    QVERIFY2(d.mean <= meanRelative * range, detail);
    if (maxRelative > 0.0) QVERIFY2(d.max > 0, name + " lossy file decoded identical?");
    ++compared;
  }
  QVERIFY(compared >= 2);
}

}  // namespace

class DicomCompressedTest : public QObject {
  Q_OBJECT
 private slots:
  void wg04LosslessEqualsReference_data() {
    QTest::addColumn<QString>("syntax");
    for (const char* syntax : {"J2KR", "JLSL", "JPLL", "RLE"}) QTest::newRow(syntax) << syntax;
  }
  void wg04LosslessEqualsReference() {
    DIAPHANE_REQUIRE_SHARED_DATA();
    QFETCH(QString, syntax);
    compareWithReference(syntax, 0.0, 0.0);
  }

  // Lossy tolerances, as fractions of each image's value range, set from the errors measured on
  // this set (in brackets, the worst file) with some margin. They catch a wrong sign, shift or
  // rescale (which give errors near the whole range), not subtle codec differences.
  // - J2KI, JPEG 2000 irreversible at WG04's high ratios: max 40% [NM1, 8 bit: 36%], mean 2%
  //   [MR1: 0.9%];
  // - JLSN, JPEG-LS near-lossless (error bounded by its NEAR parameter): max 2% [NM1: 1.4%],
  //   mean 1% [NM1: 0.5%];
  // - JPLY, JPEG extended lossy: max 15% [NM1: 13%], mean 1.5% [MR2: 0.9%].
  void wg04LossyIsClose_data() {
    QTest::addColumn<QString>("syntax");
    QTest::addColumn<double>("maxRelative");
    QTest::addColumn<double>("meanRelative");
    QTest::newRow("J2KI") << "J2KI" << 0.40 << 0.02;
    QTest::newRow("JLSN") << "JLSN" << 0.02 << 0.01;
    QTest::newRow("JPLY") << "JPLY" << 0.15 << 0.015;
  }
  void wg04LossyIsClose() {
    DIAPHANE_REQUIRE_SHARED_DATA();
    QFETCH(QString, syntax);
    QFETCH(double, maxRelative);
    QFETCH(double, meanRelative);
    compareWithReference(syntax, maxRelative, meanRelative);
  }

  void transferSyntaxesEqualExplicitLittleEndian() {
    DIAPHANE_REQUIRE_SHARED_DATA();
    const Outcome reference = load(test::sharedPath("transfer-syntaxes/In/1.dcm"));
    QVERIFY(reference.loaded);
    QCOMPARE(reference.volume.dimensions(), glm::ivec3(384, 384, 1));
    for (int index = 2; index <= 9; ++index) {
      const Outcome other =
          load(test::sharedPath(QStringLiteral("transfer-syntaxes/In/%1.dcm").arg(index)));
      const QByteArray name = QByteArray::number(index) + ".dcm";
      QVERIFY2(other.loaded, name);
      QVERIFY2(other.volume.indexToPatient() == reference.volume.indexToPatient(), name);
      QVERIFY2(std::equal(other.volume.voxels().begin(), other.volume.voxels().end(),
                          reference.volume.voxels().begin(), reference.volume.voxels().end()),
               name);
    }
  }
};

QTEST_GUILESS_MAIN(DicomCompressedTest)
#include "DicomCompressedTest.moc"
