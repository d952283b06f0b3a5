// The case manifest round-trips exactly, stores paths relative to itself, refuses bad files with
// a message naming them, and is written atomically.
#include <QTemporaryDir>
#include <QtTest>
#include <filesystem>
#include <fstream>

#include "io/CaseFile.h"
#include "model/LoadError.h"

using namespace diaphane;
namespace fs = std::filesystem;

namespace {

Case sampleCase(const fs::path& folder) {
  Case sample;
  sample.name = "Abdomen review";
  sample.volumeSource = VolumeSource{(folder / "ct" / "series").string(), "1.2.3#2"};
  Segment liver;
  liver.name = "Liver";
  liver.source = SegmentSource{SegmentSourceKind::MeshFile, (folder / "meshes/liver.vtp").string(), 0, "RAS"};
  liver.terminologyCode = "SCT:10200004";
  Segment spleen;
  spleen.name = "Spleen";
  spleen.source = SegmentSource{SegmentSourceKind::LabelMap, (folder / "labels.nii.gz").string(), 1, ""};
  sample.segments = {liver, spleen};
  sample.visualState.windowing = Windowing{55.5, 321.25};
  sample.visualState.renderMode = RenderMode::MaximumIntensity;
  // Colours that do not survive a naive float->text->float conversion.
  sample.visualState.segments = {SegmentAppearance{{0.1F, 0.7F, 1.0F / 3.0F}, 0.35F, true},
                                 SegmentAppearance{{0.615686F, 0.423529F, 0.635294F}, 1.0F, false}};
  return sample;
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string readText(const fs::path& path) {
  std::ifstream stream(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
}

}  // namespace

class CaseFileTest : public QObject {
  Q_OBJECT
 private slots:
  void roundTripsExactly() {
    QTemporaryDir dir;
    const fs::path folder = dir.path().toStdString();
    const Case original = sampleCase(folder);
    const std::string path = (folder / "review.diaphane.json").string();
    CaseFile::write(original, path);
    Diagnostics diagnostics;
    const Case loaded = CaseFile::readManifest(path, diagnostics);
    QCOMPARE(loaded.name, original.name);
    QVERIFY(loaded.volumeSource == original.volumeSource);
    QCOMPARE(loaded.segments.size(), original.segments.size());
    for (std::size_t i = 0; i < loaded.segments.size(); ++i) {
      QVERIFY(loaded.segments[i].source == original.segments[i].source);
      QCOMPARE(loaded.segments[i].name, original.segments[i].name);
      QCOMPARE(loaded.segments[i].terminologyCode, original.segments[i].terminologyCode);
    }
    QVERIFY(loaded.visualState == original.visualState);
    // Saving what was loaded gives the same bytes again.
    QCOMPARE(CaseFile::toJson(loaded, path), readText(path));
  }

  void storesPathsRelativeToTheFile() {
    QTemporaryDir dir;
    const fs::path folder = dir.path().toStdString();
    const std::string path = (folder / "review.diaphane.json").string();
    CaseFile::write(sampleCase(folder), path);
    const std::string text = readText(path);
    QVERIFY(text.find("\"meshes/liver.vtp\"") != std::string::npos);
    QVERIFY(text.find(folder.string()) == std::string::npos);
    // Moving the folder keeps the case valid.
    const fs::path moved = folder / "moved";
    fs::create_directory(moved);
    fs::copy_file(path, moved / "review.diaphane.json");
    Diagnostics diagnostics;
    const Case loaded = CaseFile::readManifest((moved / "review.diaphane.json").string(), diagnostics);
    QCOMPARE(loaded.segments[0].source.path, (moved / "meshes/liver.vtp").string());
  }

  void refusesBadFilesNamingThem_data() {
    QTest::addColumn<QString>("text");
    QTest::newRow("not json") << "{ this is not json";
    QTest::newRow("other format") << R"({"format": "something-else", "version": 1})";
    QTest::newRow("future version") << R"({"format": "diaphane-case", "version": 99})";
    QTest::newRow("bad colour") << R"({"format": "diaphane-case", "version": 1, "segments": [
        {"name": "x", "source": {"kind": "mesh", "path": "a.stl"}, "color": [2, 0, 0]}]})";
    QTest::newRow("bad kind") << R"({"format": "diaphane-case", "version": 1, "segments": [
        {"name": "x", "source": {"kind": "magic", "path": "a.stl"}, "color": [1, 0, 0]}]})";
    QTest::newRow("wrong type") << R"({"format": "diaphane-case", "version": 1, "name": 5})";
    QTest::newRow("bad mode") << R"({"format": "diaphane-case", "version": 1,
        "visualState": {"renderMode": "sparkles"}})";
  }
  void refusesBadFilesNamingThem() {
    QFETCH(QString, text);
    QTemporaryDir dir;
    const fs::path path = fs::path(dir.path().toStdString()) / "broken.diaphane.json";
    writeText(path, text.toStdString());
    Diagnostics diagnostics;
    try {
      (void)CaseFile::readManifest(path.string(), diagnostics);
      QFAIL("a bad case file was accepted");
    } catch (const LoadError& error) {
      QCOMPARE(error.diagnostic().code, DiagnosticCode::CaseFileInvalid);
      QVERIFY(std::string(error.what()).find("broken.diaphane.json") != std::string::npos);
    }
  }

  void recognisesCaseFilesOnly() {
    QTemporaryDir dir;
    const fs::path folder = dir.path().toStdString();
    CaseFile::write(sampleCase(folder), (folder / "a.json").string());
    writeText(folder / "b.json", R"({"format": "other"})");
    writeText(folder / "c.nii", "not json at all");
    QVERIFY(CaseFile::looksLikeCaseFile((folder / "a.json").string()));
    QVERIFY(!CaseFile::looksLikeCaseFile((folder / "b.json").string()));
    QVERIFY(!CaseFile::looksLikeCaseFile((folder / "c.nii").string()));
    QVERIFY(!CaseFile::looksLikeCaseFile((folder / "missing.json").string()));
  }

  void readOnlyTargetKeepsTheOldFile() {
    QTemporaryDir dir;
    const fs::path path = fs::path(dir.path().toStdString()) / "locked.diaphane.json";
    writeText(path, "old contents");
    fs::permissions(path, fs::perms::owner_read | fs::perms::group_read);
    QVERIFY_THROWS_EXCEPTION(LoadError, CaseFile::write(sampleCase(path.parent_path()), path.string()));
    QCOMPARE(readText(path), std::string("old contents"));
    // No temporary file is left behind.
    int entries = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(path.parent_path())) ++entries;
    QCOMPARE(entries, 1);
  }

  void missingFolderFailsCleanly() {
    QTemporaryDir dir;
    const fs::path path = fs::path(dir.path().toStdString()) / "no-such-folder" / "x.json";
    try {
      CaseFile::write(sampleCase(path.parent_path()), path.string());
      QFAIL("write into a missing folder succeeded");
    } catch (const LoadError& error) {
      QCOMPARE(error.diagnostic().code, DiagnosticCode::WriteFailed);
    }
  }
};

QTEST_GUILESS_MAIN(CaseFileTest)
#include "CaseFileTest.moc"
