// Every input committed under tests/io/data/fuzz-regressions/<target>/ goes through the same reader
// calls as that libFuzzer target of fuzz/targets (same extension, same entry points, the fuzz
// targets' 64 MiB memory budget), in the normal build: each must load or end in a LoadError that
// names the file. A crash, an abort or any other exception fails. Where the harm was invisible
// without a sanitizer (a leak, an invalid free, a huge allocation never touched), INPUT.reason
// beside the input holds a part of the error text the fix gives, so that the test still fails
// when the check that refuses the input is taken away. See docs/fuzzing.md.
#include <QDir>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QtTest>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <stdexcept>

#include "io/CaseFile.h"
#include "io/CaseLoader.h"
#include "io/dicom/DicomSeriesReader.h"
#include "io/mesh/MeshFileReader.h"
#include "io/volume/MetaImageReader.h"
#include "io/volume/NiftiReader.h"
#include "io/volume/NrrdReader.h"
#include "model/LoadError.h"
#include "util/MemoryBudget.h"

using namespace diaphane;

namespace {

constexpr std::uint64_t kFuzzMemoryBudgetBytes = 64ULL << 20;  // FuzzTarget::kMemoryBudgetBytes

LoadOptions oneThread() {
  LoadOptions options;
  options.threads = 1;
  return options;
}

// The reader calls of fuzz/targets/fuzz_case_file.cpp: open, then the manifest's round trip.
void readCaseFile(const std::string& path) {
  Diagnostics diagnostics;
  try {
    (void)CaseLoader::open({path}, diagnostics, oneThread());
  } catch (const LoadError&) {
    // a normal outcome; the round trip below still runs, as in the target
  }
  Case manifest;
  try {
    manifest = CaseFile::readManifest(path, diagnostics);
  } catch (const LoadError&) {
    return;
  }
  const std::string copy =
      (std::filesystem::path(path).parent_path() / "roundtrip.diaphane.json").string();
  std::ofstream(copy, std::ios::trunc) << CaseFile::toJson(manifest, copy);
  try {
    (void)CaseFile::readManifest(copy, diagnostics);
  } catch (const LoadError& error) {  // what we wrote must read back: not a normal outcome
    throw std::runtime_error(std::string("the written manifest does not read back: ") +
                             error.what());
  }
}

struct FuzzTargetReader {
  std::string extension;
  std::function<void(const std::string&)> read;
};

void readMesh(const std::string& path) {
  Diagnostics diagnostics;
  (void)MeshFileReader::read(path, diagnostics);
}

// Target name -> what it does with its input (fuzz/targets/<name>.cpp).
const std::map<std::string, FuzzTargetReader>& readers() {
  static const std::map<std::string, FuzzTargetReader> table{
      {"fuzz_dicom",
       {".dcm",
        [](const std::string& path) {
          Diagnostics diagnostics;
          (void)DicomSeriesReader(oneThread()).read(path, "", diagnostics);
        }}},
      {"fuzz_nifti",
       {".nii",
        [](const std::string& path) {
          Diagnostics diagnostics;
          (void)NiftiReader::read(path, diagnostics, oneThread());
        }}},
      {"fuzz_nrrd",
       {".seg.nrrd",
        [](const std::string& path) {
          Diagnostics diagnostics;
          try {
            (void)NrrdReader::read(path, diagnostics, oneThread());
          } catch (const LoadError&) {
            // the target goes on to the label descriptions either way
          }
          (void)NrrdReader::readLabelDescriptions(path, diagnostics);
        }}},
      {"fuzz_metaimage",
       {".mha",
        [](const std::string& path) {
          Diagnostics diagnostics;
          (void)MetaImageReader::read(path, diagnostics, oneThread());
        }}},
      {"fuzz_mesh_stl", {".stl", readMesh}},
      {"fuzz_mesh_ply", {".ply", readMesh}},
      {"fuzz_mesh_vtk", {".vtk", readMesh}},
      {"fuzz_mesh_obj", {".obj", readMesh}},
      {"fuzz_case_file", {".diaphane.json", readCaseFile}},
  };
  return table;
}

// The part of the error text that says which check refused the input; empty when any will do.
QString expectedReasonFor(const QString& input) {
  QFile file(input + QStringLiteral(".reason"));
  if (!file.open(QIODevice::ReadOnly)) return {};
  return QString::fromUtf8(file.readAll()).trimmed();
}

QString regressionsFolder() {
  return QStringLiteral(DIAPHANE_SOURCE_DIR "/tests/io/data/fuzz-regressions");
}

}  // namespace

class FuzzRegressionTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { MemoryBudget::setLimitBytes(kFuzzMemoryBudgetBytes); }

  void everyFolderIsATarget() {
    const QStringList targets =
        QDir(regressionsFolder()).entryList(QDir::Dirs | QDir::NoDotAndDotDot);
    QVERIFY2(!targets.isEmpty(), "no regression inputs committed");
    for (const QString& target : targets) {
      QVERIFY2(readers().count(target.toStdString()) == 1,
               qPrintable("no fuzz target named " + target));
      QVERIFY2(
          !QDir(regressionsFolder() + "/" + target).entryList({"*.bin"}, QDir::Files).isEmpty(),
          qPrintable(target + " holds no input"));
    }
  }

  void inputLoadsOrFailsCleanly_data() {
    QTest::addColumn<QString>("target");
    QTest::addColumn<QString>("input");
    const QDir root(regressionsFolder());
    for (const QString& target : root.entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
      for (const QString& input : QDir(root.filePath(target)).entryList(QDir::Files, QDir::Name)) {
        if (input.endsWith(QStringLiteral(".reason"))) continue;
        QTest::newRow(qPrintable(target + "/" + input))
            << target << root.filePath(target + "/" + input);
      }
    }
  }

  void inputLoadsOrFailsCleanly() {
    QFETCH(QString, target);
    QFETCH(QString, input);
    const auto reader = readers().find(target.toStdString());
    QVERIFY(reader != readers().end());
    // The readers dispatch on the extension, as the target's private file has it.
    QTemporaryDir folder;
    QVERIFY(folder.isValid());
    const QString path =
        folder.filePath(QStringLiteral("input") + QString::fromStdString(reader->second.extension));
    QVERIFY(QFile::copy(input, path));
    QElapsedTimer timer;
    timer.start();
    const QString expectedReason = expectedReasonFor(input);
    try {
      reader->second.read(path.toStdString());
      QVERIFY2(expectedReason.isEmpty(),
               qPrintable("loaded, but expected a LoadError: " + expectedReason));
    } catch (const LoadError& error) {
      QVERIFY2(!error.diagnostic().file.empty(), error.what());  // the error names the file
      QVERIFY2(QString::fromUtf8(error.what()).contains(expectedReason), error.what());
    } catch (const std::exception& error) {
      QFAIL(qPrintable(QString("not a LoadError: ") + error.what()));
    }
    // The fuzz targets run with a 10 s per-input limit; a fixed input is far below it.
    QVERIFY2(timer.elapsed() < 10000, qPrintable(QString::number(timer.elapsed()) + " ms"));
  }
};

QTEST_GUILESS_MAIN(FuzzRegressionTest)
#include "FuzzRegressionTest.moc"
