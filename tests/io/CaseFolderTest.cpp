// A folder that holds one case file (*.diaphane.json) opens that case, whatever else it holds
// (the demo folder has its CT and meshes beside the case, which once read as a mask folder);
// a folder with several case files is an error that names them; other folders are unchanged.
#include <QTemporaryDir>
#include <QtTest>
#include <filesystem>
#include <fstream>

#include "TestData.h"
#include "io/CaseLoader.h"
#include "io/InputClassifier.h"
#include "model/LoadError.h"

using namespace diaphane;
namespace fs = std::filesystem;

namespace {

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// A unit cube as OBJ, triangles counter-clockwise seen from outside.
void writeCube(const fs::path& path) {
  writeText(path,
            "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
            "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
            "f 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n");
}

void writeCase(const fs::path& path, const std::string& name) {
  writeText(path, R"({"format": "diaphane-case", "version": 1, "name": ")" + name +
                      R"(", "segments": [{"name": "Cube", "color": [1, 0.5, 0], "opacity": 1, )"
                      R"("visible": true, "source": {"kind": "mesh", "path": "cube.obj"}}]})");
}

}  // namespace

class CaseFolderTest : public QObject {
  Q_OBJECT
 private slots:
  void theDemoFolderIsItsCase() {
    const std::string folder = test::repoPath("data/demo");
    QCOMPARE(InputClassifier::classify(folder), InputKind::CaseFile);
    QCOMPARE(fs::path(InputClassifier::caseFileFor(folder)).filename().string(),
             std::string("demo.diaphane.json"));
  }

  void aFolderWithOneCaseFileOpensIt() {
    QTemporaryDir dir;
    const fs::path folder = dir.path().toStdString();
    writeCube(folder / "cube.obj");
    writeCase(folder / "study.diaphane.json", "Study");
    QCOMPARE(InputClassifier::classify(folder.string()), InputKind::CaseFile);
    QCOMPARE(InputClassifier::caseFileFor(folder.string()),
             (folder / "study.diaphane.json").string());
    Diagnostics diagnostics;
    const Case opened = CaseLoader::open({folder.string()}, diagnostics);
    QCOMPARE(opened.name, std::string("Study"));
    QCOMPARE(opened.segments.size(), std::size_t{1});
    QCOMPARE(opened.segments.front().mesh->triangleCount(), std::size_t{12});
  }

  void aFolderWithTwoCaseFilesNamesThem() {
    QTemporaryDir dir;
    const fs::path folder = dir.path().toStdString();
    writeCube(folder / "cube.obj");
    writeCase(folder / "before.diaphane.json", "Before");
    writeCase(folder / "after.diaphane.json", "After");
    QCOMPARE(InputClassifier::classify(folder.string()), InputKind::CaseFile);
    QCOMPARE(InputClassifier::caseFilesIn(folder.string()).size(), std::size_t{2});
    try {
      Diagnostics diagnostics;
      (void)CaseLoader::open({folder.string()}, diagnostics);
      QFAIL("a folder with two case files opened");
    } catch (const LoadError& error) {
      QCOMPARE(error.diagnostic().code, DiagnosticCode::CaseFolderAmbiguous);
      const std::string message = error.what();
      QVERIFY2(message.find(folder.string()) != std::string::npos, message.c_str());
      QVERIFY2(message.find("2 case files (after.diaphane.json, before.diaphane.json)") !=
                   std::string::npos,
               message.c_str());
      QVERIFY2(message.find("open one of them") != std::string::npos, message.c_str());
    }
  }

  void aFolderWithoutCaseFileIsUnchanged() {
    QTemporaryDir dir;
    const fs::path folder = dir.path().toStdString();
    writeCube(folder / "cube.obj");
    writeText(folder / "notes.json", "{}");  // not a case file: the name says so
    QVERIFY(InputClassifier::caseFilesIn(folder.string()).empty());
    QCOMPARE(InputClassifier::classify(folder.string()), InputKind::Dicom);
    QCOMPARE(InputClassifier::caseFileFor(folder.string()), folder.string());
  }
};

QTEST_GUILESS_MAIN(CaseFolderTest)
#include "CaseFolderTest.moc"
