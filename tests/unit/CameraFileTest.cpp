// A camera file (`diaphane render --camera FILE.json`) round-trips exactly, keeps the defaults
// for missing keys, refuses bad cameras with a message naming the file and the key, is
// size-checked before reading, and holds the same object as a case file's "visualState.camera".
#include <QTemporaryDir>
#include <QtTest>
#include <filesystem>
#include <fstream>

#include "io/CameraFile.h"
#include "io/CaseFile.h"
#include "model/LoadError.h"

using namespace diaphane;
namespace fs = std::filesystem;

namespace {

// Values that need all their digits to come back the same.
Camera sampleCamera() {
  return Camera{{100.125, -400.0 / 3.0, 1e-7}, {1.0, 2.0, 3.0}, {0.1, 0.0, 1.0}, 42.5};
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace

class CameraFileTest : public QObject {
  Q_OBJECT
 private slots:
  void roundTripsExactly() {
    QTemporaryDir dir;
    const fs::path path = fs::path(dir.path().toStdString()) / "view.json";
    const std::string text = CameraFile::toJsonText(sampleCamera());
    writeText(path, text);
    const Camera loaded = CameraFile::read(path.string());
    QVERIFY(loaded == sampleCamera());
    QCOMPARE(CameraFile::toJsonText(loaded), text);
    QVERIFY(text.find("\"viewAngle\": 42.5") != std::string::npos);
  }

  void missingKeysKeepTheDefaults() {
    Camera expected;
    expected.viewAngleDegrees = 60.0;
    QVERIFY(CameraFile::fromJsonText(R"({"viewAngle": 60})", "a.json") == expected);
    QVERIFY(CameraFile::fromJsonText("{}", "a.json") == Camera{});
    // Unknown keys are ignored, as in the case file.
    QVERIFY(CameraFile::fromJsonText(R"({"note": "from the tumour board"})", "a.json") == Camera{});
  }

  void acceptsHugeAndTinyFiniteVectors() {
    // The parallel test must not overflow or underflow on extreme but valid values.
    const Camera camera = CameraFile::fromJsonText(
        R"({"position": [0, -1e300, 0], "focalPoint": [0, 1e300, 0], "viewUp": [0, 0, 1e-300]})",
        "extreme.json");
    QCOMPARE(camera.viewUp.z, 1e-300);
  }

  void refusesBadCamerasNamingTheFile_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("expected");  // in the message, beside the file name
    QTest::newRow("not json") << "{ nope"
                              << "parse error";
    QTest::newRow("not an object") << "[1, 2, 3]"
                                   << "\"camera\" must be an object";
    QTest::newRow("short vector") << R"({"position": [1, 2]})"
                                  << "camera.position";
    QTest::newRow("string component") << R"({"focalPoint": [0, "1", 2]})"
                                      << "camera.focalPoint[1]";
    QTest::newRow("overflow") << R"({"position": [0, -1e999, 0]})"
                              << "overflow";
    QTest::newRow("angle text") << R"({"viewAngle": "wide"})"
                                << "camera.viewAngle";
    QTest::newRow("angle zero") << R"({"viewAngle": 0})"
                                << "camera.viewAngle";
    QTest::newRow("angle negative") << R"({"viewAngle": -30})"
                                    << "camera.viewAngle";
    QTest::newRow("angle 180") << R"({"viewAngle": 180})"
                               << "camera.viewAngle";
    QTest::newRow("at the focal point") << R"({"position": [5, 5, 5], "focalPoint": [5, 5, 5]})"
                                        << "camera.position";
    QTest::newRow("too far") << R"({"position": [0, -1.5e308, 0], "focalPoint": [0, 1.5e308, 0]})"
                             << "camera.position";
    QTest::newRow("up along the view") << R"({"viewUp": [0, -2, 0]})"
                                       << "camera.viewUp";
    QTest::newRow("up zero") << R"({"viewUp": [0, 0, 0]})"
                             << "camera.viewUp";
  }
  void refusesBadCamerasNamingTheFile() {
    QFETCH(QString, text);
    QFETCH(QString, expected);
    QTemporaryDir dir;
    const fs::path path = fs::path(dir.path().toStdString()) / "broken-camera.json";
    writeText(path, text.toStdString());
    try {
      (void)CameraFile::read(path.string());
      QFAIL("a bad camera was accepted");
    } catch (const LoadError& error) {
      const std::string message = error.what();
      QCOMPARE(error.diagnostic().code, DiagnosticCode::Malformed);
      QVERIFY2(message.find("broken-camera.json") != std::string::npos, message.c_str());
      QVERIFY2(message.find(expected.toStdString()) != std::string::npos, message.c_str());
    }
  }

  void textErrorsNameTheGivenFile() {
    try {
      (void)CameraFile::fromJsonText(R"({"viewAngle": 200})", "from-the-command-line.json");
      QFAIL("a bad camera was accepted");
    } catch (const LoadError& error) {
      QCOMPARE(error.diagnostic().file, std::string("from-the-command-line.json"));
    }
  }

  void missingFileIsNotFound() {
    QTemporaryDir dir;
    const fs::path path = fs::path(dir.path().toStdString()) / "missing.json";
    try {
      (void)CameraFile::read(path.string());
      QFAIL("a missing file was read");
    } catch (const LoadError& error) {
      QCOMPARE(error.diagnostic().code, DiagnosticCode::FileNotFound);
      QCOMPARE(error.diagnostic().file, path.string());
    }
  }

  void refusesAnOversizedFileBeforeReadingIt() {
    QTemporaryDir dir;
    const fs::path path = fs::path(dir.path().toStdString()) / "huge.json";
    // Valid JSON padded past the limit: only the size can refuse it.
    writeText(path, "{}" + std::string(CameraFile::kMaxFileBytes, ' '));
    try {
      (void)CameraFile::read(path.string());
      QFAIL("an oversized camera file was read");
    } catch (const LoadError& error) {
      QCOMPARE(error.diagnostic().code, DiagnosticCode::Malformed);
      QVERIFY(std::string(error.what()).find("huge.json") != std::string::npos);
    }
  }

  void caseFileHoldsTheSameObject() {
    QTemporaryDir dir;
    const fs::path folder = dir.path().toStdString();
    const std::string cameraText = CameraFile::toJsonText(sampleCamera());
    const fs::path casePath = folder / "with-camera.diaphane.json";
    writeText(casePath, R"({"format": "diaphane-case", "version": 1, "visualState": {"camera": )" +
                            cameraText + "}}");
    Diagnostics diagnostics;
    const Case loaded = CaseFile::readManifest(casePath.string(), diagnostics);
    QVERIFY(loaded.visualState.camera == sampleCamera());
    // And a camera the case file refuses is refused there as a case file error, with its path.
    writeText(casePath, R"({"format": "diaphane-case", "version": 1,
        "visualState": {"camera": {"viewAngle": 0}}})");
    try {
      (void)CaseFile::readManifest(casePath.string(), diagnostics);
      QFAIL("a bad camera was accepted in a case file");
    } catch (const LoadError& error) {
      QCOMPARE(error.diagnostic().code, DiagnosticCode::CaseFileInvalid);
      QVERIFY(error.diagnostic().param("reason").find("visualState.camera.viewAngle") !=
              std::string::npos);
    }
  }
};

QTEST_GUILESS_MAIN(CameraFileTest)
#include "CameraFileTest.moc"
