// Robustness on pydicom's test files: every file either loads or fails with the diagnostic code
// recorded in tests/io/data/dicom/pydicom-expected.tsv. A file missing from the table fails, so
// new test data cannot slip through unchecked. Only file names and codes are printed.
#include <QDirIterator>
#include <QFile>
#include <QtTest>
#include <map>

#include "TestData.h"
#include "io/dicom/DicomSeriesReader.h"
#include "model/LoadError.h"

using namespace diaphane;

namespace {

const QString kRoot = QStringLiteral("pydicom-testfiles/src/pydicom/data/test_files");

std::map<QString, QString> expectedOutcomes() {
  std::map<QString, QString> table;
  QFile file(QStringLiteral(DIAPHANE_SOURCE_DIR "/tests/io/data/dicom/pydicom-expected.tsv"));
  if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) return table;
  while (!file.atEnd()) {
    const QString line = QString::fromUtf8(file.readLine()).trimmed();
    if (line.isEmpty() || line.startsWith('#')) continue;
    const QStringList fields = line.split('\t');
    if (fields.size() >= 2) table[fields[0]] = fields[1];
  }
  return table;
}

// "loads", or the code name of the LoadError.
QString outcomeOf(const std::string& path) {
  Diagnostics diagnostics;
  try {
    const Volume volume = DicomSeriesReader().read(path, "", diagnostics);
    return volume.voxelCount() > 0 ? QStringLiteral("loads") : QStringLiteral("empty-volume");
  } catch (const LoadError& error) {
    return QString::fromLatin1(codeName(error.diagnostic().code));
  }
}

}  // namespace

class DicomPydicomFilesTest : public QObject {
  Q_OBJECT
 private slots:
  void everyFileLoadsOrFailsAsRecorded() {
    DIAPHANE_REQUIRE_SHARED_DATA();
    const auto expected = expectedOutcomes();
    const QString root = QString::fromStdString(test::sharedPath(kRoot));
    QDirIterator it(root, QDir::Files, QDirIterator::Subdirectories);
    QStringList mismatches;
    int checked = 0;
    int loaded = 0;
    while (it.hasNext()) {
      const QString path = it.next();
      const QString relative = QDir(root).relativeFilePath(path);
      const QString actual = outcomeOf(path.toStdString());
      const auto found = expected.find(relative);
      if (found == expected.end()) {
        mismatches << relative + "\t" + actual + "\t(not in table)";
      } else if (found->second != actual) {
        mismatches << relative + "\t" + actual + "\t(expected " + found->second + ")";
      }
      ++checked;
      loaded += actual == "loads" ? 1 : 0;
    }
    for (const QString& line : mismatches) qWarning("%s", qPrintable(line));
    QVERIFY2(expected.size() > 100, "expected-outcome table missing or short");
    QVERIFY2(mismatches.isEmpty(),
             qPrintable(QStringLiteral("%1 files differ").arg(mismatches.size())));
    QCOMPARE(checked, int(expected.size()));
    QVERIFY(loaded >= 30);
  }

  // The same image in several encodings must decode to the same voxels and geometry.
  void encodingsOfOneImageAgree_data() {
    QTest::addColumn<QString>("reference");
    QTest::addColumn<QString>("variant");
    for (const char* variant :
         {"MR_small_bigendian.dcm", "MR_small_expb.dcm", "MR_small_implicit.dcm",
          "MR_small_RLE.dcm", "MR_small_jp2klossless.dcm", "MR_small_jpeg_ls_lossless.dcm",
          "MR_small_padded.dcm"}) {
      QTest::newRow(variant) << "MR_small.dcm" << variant;
    }
  }
  void encodingsOfOneImageAgree() {
    DIAPHANE_REQUIRE_SHARED_DATA();
    QFETCH(QString, reference);
    QFETCH(QString, variant);
    Diagnostics diagnostics;
    const DicomSeriesReader reader;
    const Volume a = reader.read(test::sharedPath(kRoot + "/" + reference), "", diagnostics);
    const Volume b = reader.read(test::sharedPath(kRoot + "/" + variant), "", diagnostics);
    QCOMPARE(b.dimensions(), a.dimensions());
    QVERIFY(b.indexToPatient() == a.indexToPatient());
    QVERIFY(std::equal(a.voxels().begin(), a.voxels().end(), b.voxels().begin(), b.voxels().end()));
    const auto [low, high] = a.valueRange();
    QVERIFY(high > low);  // not a blank image
  }

  // A DICOMDIR is not trusted: the folder it indexes is scanned, with a warning.
  void dicomdirFallsBackToFolderScan() {
    DIAPHANE_REQUIRE_SHARED_DATA();
    const std::string dicomdir = test::sharedPath(kRoot + "/dicomdirtests/DICOMDIR");
    if (!QFile::exists(QString::fromStdString(dicomdir))) QSKIP("no dicomdirtests/DICOMDIR");
    Diagnostics diagnostics;
    const auto entries = DicomSeriesReader().scan(dicomdir, diagnostics);
    QVERIFY(diagnostics.has(DiagnosticCode::DicomdirFallback));
    QVERIFY(!entries.empty());
  }
};

QTEST_GUILESS_MAIN(DicomPydicomFilesTest)
#include "DicomPydicomFilesTest.moc"
