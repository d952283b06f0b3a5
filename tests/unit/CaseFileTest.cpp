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
  liver.source =
      SegmentSource{SegmentSourceKind::MeshFile, (folder / "meshes/liver.vtp").string(), 0, "RAS"};
  liver.terminologyCode = "SCT:10200004";
  Segment spleen;
  spleen.name = "Spleen";
  spleen.source =
      SegmentSource{SegmentSourceKind::LabelMap, (folder / "labels.nii.gz").string(), 1, ""};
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

// Every field of the visual state away from its default, with values that need all their digits.
VisualState everyFieldSet() {
  VisualState state;
  state.windowing = Windowing{-600.0, 1500.0};
  state.colorAdjustment = ColorAdjustment{-37.5, 0.1, -0.2, 1.0 / 3.0};
  state.transferFunction.enabled = false;
  state.transferFunction.unitDistanceMm = 2.5;
  state.transferFunction.greyscaleOpacity = 0.3F;
  state.transferFunction.points = {{-1000.0, {0.0F, 0.0F, 0.0F, 0.0F}},
                                   {0.1, {0.1F, 1.0F / 3.0F, 0.7F, 0.03F}},
                                   {0.1, {1.0F, 0.9F, 0.8F, 1.0F}},  // a tie: a step
                                   {3071.0, {1.0F, 1.0F, 1.0F, 1.0F}}};
  state.roi = RegionOfInterest{
      true, RoiShape::Sphere, {10.25, -3.0, 1e-3}, {20.0, 30.5, 0.1}, {15.0, -30.0, 1.0 / 7.0},
      true};
  state.gradientShading = true;
  state.renderMode = RenderMode::VolumeOnly;
  state.background = {0.1F, 0.2F, 1.0F / 3.0F};
  state.camera = Camera{{100.0, -400.0, 50.5}, {1.0, 2.0, 3.0}, {0.0, 0.1, 1.0}, 42.5};
  state.cameraBookmarks = {
      {"Tumour from the left", Camera{{300.0, 0.0, 0.0}, {}, {0.0, 0.0, 1.0}, 25.0}},
      {"Überblick", Camera{}}};
  return state;
}

// A case file whose visual state is `visualState` (JSON text).
std::string caseWithVisualState(const std::string& visualState) {
  return R"({"format": "diaphane-case", "version": 1, "visualState": )" + visualState + "}";
}

Case loadText(const fs::path& path, const std::string& text) {
  writeText(path, text);
  Diagnostics diagnostics;
  return CaseFile::readManifest(path.string(), diagnostics);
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

  void roundTripsEveryVisualStateField() {
    QTemporaryDir dir;
    const fs::path folder = dir.path().toStdString();
    Case original = sampleCase(folder);
    const std::vector<SegmentAppearance> segments = original.visualState.segments;
    original.visualState = everyFieldSet();
    original.visualState.segments = segments;
    const std::string path = (folder / "full.diaphane.json").string();
    CaseFile::write(original, path);
    Diagnostics diagnostics;
    const Case loaded = CaseFile::readManifest(path, diagnostics);
    QVERIFY(loaded.visualState.camera.has_value());
    QVERIFY(loaded.visualState.transferFunction == original.visualState.transferFunction);
    QVERIFY(loaded.visualState.roi == original.visualState.roi);
    QVERIFY(loaded.visualState == original.visualState);
    const std::string text = readText(path);
    QCOMPARE(CaseFile::toJson(loaded, path), text);
    // Floats are written in their shortest form, not as the digits of the double they widen to.
    QVERIFY(text.find("\"greyscaleOpacity\": 0.3,") != std::string::npos);
    QVERIFY(text.find("\"shape\": \"sphere\"") != std::string::npos);
  }

  void omitsAnUnsetCamera() {
    QTemporaryDir dir;
    const fs::path folder = dir.path().toStdString();
    const std::string text = CaseFile::toJson(sampleCase(folder), (folder / "a.json").string());
    QVERIFY(text.find("\"camera\"") == std::string::npos);
    QVERIFY(text.find("\"transferFunction\"") != std::string::npos);
  }

  void readsVersion1FilesWithOnlyTheOldKeys() {
    QTemporaryDir dir;
    const fs::path path = fs::path(dir.path().toStdString()) / "old.diaphane.json";
    const Case loaded = loadText(path, R"({"format": "diaphane-case", "version": 1, "name": "Old",
        "segments": [{"name": "Liver", "source": {"kind": "mesh", "path": "liver.vtp"},
                      "color": [1, 0.5, 0], "opacity": 0.5, "visible": false}],
        "visualState": {"windowing": {"level": 50, "width": 350}, "renderMode": "mip"}})");
    VisualState expected;
    expected.windowing = Windowing{50.0, 350.0};
    expected.renderMode = RenderMode::MaximumIntensity;
    expected.segments = {SegmentAppearance{{1.0F, 0.5F, 0.0F}, 0.5F, false}};
    QVERIFY(loaded.visualState == expected);
    QVERIFY(!loaded.visualState.camera.has_value());
    QVERIFY(loaded.visualState.transferFunction == TransferFunction::ctSoftTissue());
  }

  void missingKeysKeepTheDefaults() {
    QTemporaryDir dir;
    const fs::path path = fs::path(dir.path().toStdString()) / "partial.diaphane.json";
    const Case loaded = loadText(path, caseWithVisualState(R"({
        "transferFunction": {"enabled": false}, "roi": {"shape": "sphere"},
        "colorAdjustment": {"hue": 90}, "camera": {"viewAngle": 20}})"));
    const VisualState defaults;
    QVERIFY(!loaded.visualState.transferFunction.enabled);
    QVERIFY(loaded.visualState.transferFunction.points == defaults.transferFunction.points);
    QCOMPARE(loaded.visualState.roi.shape, RoiShape::Sphere);
    QVERIFY(loaded.visualState.roi.halfSize == defaults.roi.halfSize);
    QCOMPARE(loaded.visualState.colorAdjustment.hueDegrees, 90.0);
    QCOMPARE(loaded.visualState.colorAdjustment.saturation, defaults.colorAdjustment.saturation);
    QVERIFY(loaded.visualState.camera.has_value());
    QCOMPARE(loaded.visualState.camera->viewAngleDegrees, 20.0);
    QVERIFY(loaded.visualState.camera->position == Camera{}.position);
    // An explicit null camera is the same as none.
    QVERIFY(!loadText(path, caseWithVisualState(R"({"camera": null})")).visualState.camera);
  }

  void refusesBadVisualStatesNamingThem_data() {
    QTest::addColumn<QString>("visualState");
    QTest::addColumn<QString>("expected");  // in the message, beside the file name
    const auto row = [](const char* name, const char* visualState, const char* expected) {
      QTest::newRow(name) << QString(visualState) << QString(expected);
    };
    row("background colour", R"({"background": [0, 1.5, 0]})", "visualState.background[1]");
    row("colour shape", R"({"background": [0, 0]})", "visualState.background");
    row("point alpha", R"({"transferFunction": {"points": [{"hu": 0, "rgba": [0, 0, 0, 1.2]}]}})",
        "visualState.transferFunction.points[0].rgba[3]");
    row("point colour", R"({"transferFunction": {"points": [{"hu": 0, "rgba": [-0.1, 0, 0, 1]}]}})",
        "visualState.transferFunction.points[0].rgba[0]");
    row("point without hu", R"({"transferFunction": {"points": [{"rgba": [0, 0, 0, 0]}]}})",
        "visualState.transferFunction.points[0]");
    row("points unsorted", R"({"transferFunction": {"points": [{"hu": 10, "rgba": [0, 0, 0, 0]},
        {"hu": 10, "rgba": [0, 0, 0, 0]}, {"hu": 5, "rgba": [0, 0, 0, 0]}]}})",
        "visualState.transferFunction.points[2].hu");
    row("greyscale opacity", R"({"transferFunction": {"greyscaleOpacity": 1.01}})",
        "visualState.transferFunction.greyscaleOpacity");
    row("unit distance", R"({"transferFunction": {"unitDistance": 0}})",
        "visualState.transferFunction.unitDistance");
    row("half size zero", R"({"roi": {"halfSize": [10, 0, 10]}})", "visualState.roi.halfSize");
    row("half size negative", R"({"roi": {"halfSize": [-1, 10, 10]}})", "visualState.roi.halfSize");
    row("roi shape", R"({"roi": {"shape": "cube"}})", "visualState.roi.shape");
    row("roi centre", R"({"roi": {"center": [1, 2]}})", "visualState.roi.center");
    row("saturation", R"({"colorAdjustment": {"saturation": -0.5}})",
        "visualState.colorAdjustment.saturation");
    row("contrast", R"({"colorAdjustment": {"contrast": -1}})",
        "visualState.colorAdjustment.contrast");
    row("brightness high", R"({"colorAdjustment": {"brightness": 1.5}})",
        "visualState.colorAdjustment.brightness");
    row("brightness low", R"({"colorAdjustment": {"brightness": -1.01}})",
        "visualState.colorAdjustment.brightness");
    row("view angle zero", R"({"camera": {"viewAngle": 0}})", "visualState.camera.viewAngle");
    row("view angle 180", R"({"camera": {"viewAngle": 180}})", "visualState.camera.viewAngle");
    row("camera at focus", R"({"camera": {"position": [1, 2, 3], "focalPoint": [1, 2, 3]}})",
        "visualState.camera.position");
    row("up along view", R"({"camera": {"position": [0, -10, 0], "viewUp": [0, 3, 0]}})",
        "visualState.camera.viewUp");
    row("up zero", R"({"camera": {"viewUp": [0, 0, 0]}})", "visualState.camera.viewUp");
    row("bookmarks not a list", R"({"cameraBookmarks": {}})", "visualState.cameraBookmarks");
    row("bookmark without camera", R"({"cameraBookmarks": [{"name": "a"}]})",
        "visualState.cameraBookmarks[0]");
    row("bookmark camera", R"({"cameraBookmarks": [{"name": "a", "camera": {"viewAngle": 0}}]})",
        "visualState.cameraBookmarks[0].camera.viewAngle");
    row("bookmark name", R"({"cameraBookmarks": [{"name": 3, "camera": {}}]})",
        "visualState.cameraBookmarks[0].name");
    // JSON has no NaN or infinity: the parser refuses an overflowing literal, and a float field
    // refuses what a float cannot hold.
    row("overflowing number", R"({"colorAdjustment": {"hue": 1e999}})", "overflow");
    row("float overflow", R"({"transferFunction": {"greyscaleOpacity": 1e300}})",
        "visualState.transferFunction.greyscaleOpacity");
    row("null number", R"({"windowing": {"level": null}})", "visualState.windowing.level");
    row("window width", R"({"windowing": {"width": 0}})", "visualState.windowing.width");
    row("boolean", R"({"gradientShading": "yes"})", "visualState.gradientShading");
    row("not an object", R"({"roi": [1, 2, 3]})", "visualState.roi");
  }
  void refusesBadVisualStatesNamingThem() {
    QFETCH(QString, visualState);
    QFETCH(QString, expected);
    QTemporaryDir dir;
    const fs::path path = fs::path(dir.path().toStdString()) / "broken.diaphane.json";
    try {
      (void)loadText(path, caseWithVisualState(visualState.toStdString()));
      QFAIL("a bad visual state was accepted");
    } catch (const LoadError& error) {
      const std::string message = error.what();
      QCOMPARE(error.diagnostic().code, DiagnosticCode::CaseFileInvalid);
      QVERIFY2(message.find("broken.diaphane.json") != std::string::npos, message.c_str());
      QVERIFY2(message.find(expected.toStdString()) != std::string::npos, message.c_str());
    }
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
    const Case loaded =
        CaseFile::readManifest((moved / "review.diaphane.json").string(), diagnostics);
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
    QVERIFY_THROWS_EXCEPTION(LoadError,
                             CaseFile::write(sampleCase(path.parent_path()), path.string()));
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
