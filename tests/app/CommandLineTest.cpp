// `diaphane --version`, `diaphane info` on the demo case (text and JSON) and on bad input:
// exit code 0 for success, 1 for an input error with a message naming the file, 2 for a usage
// error, never a crash. What a new user met first: the demo folder read as a mask folder, a
// refused DICOM file that exited 0, a volume printed from NaN, a mistyped command that opened
// the window (and aborted without a display).
#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcuid.h>

#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>
#include <vector>

#include "TestData.h"

namespace {

struct Run {
  int exitCode = -1;
  QProcess::ExitStatus status = QProcess::CrashExit;
  QString out;
  QString err;
};

// Without a display: a command that opened a window would abort at once instead of waiting.
QProcessEnvironment withoutDisplay() {
  QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
  environment.remove(QStringLiteral("DISPLAY"));
  environment.remove(QStringLiteral("WAYLAND_DISPLAY"));
  environment.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("xcb"));
  return environment;
}

Run runDiaphane(const QStringList& arguments,
                const QProcessEnvironment& environment = QProcessEnvironment::systemEnvironment()) {
  QProcess process;
  process.setProcessEnvironment(environment);
  process.start(QStringLiteral(DIAPHANE_EXECUTABLE), arguments);
  Run run;
  if (!process.waitForFinished(180000)) return run;
  run.exitCode = process.exitCode();
  run.status = process.exitStatus();
  run.out = QString::fromUtf8(process.readAllStandardOutput());
  run.err = QString::fromUtf8(process.readAllStandardError());
  return run;
}

QString demoCase() {
  return QString::fromStdString(diaphane::test::repoPath("data/demo/demo.diaphane.json"));
}

QString demoFolder() { return QString::fromStdString(diaphane::test::repoPath("data/demo")); }

void writeText(const QString& path, const QByteArray& text) {
  QFile file(path);
  QVERIFY(file.open(QIODevice::WriteOnly));
  file.write(text);
}

// A unit cube as OBJ: `inward` flips every triangle, `open` leaves the top face out.
QByteArray cubeObj(bool inward, bool open) {
  QByteArray text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n";
  const int faces[12][3] = {{1, 3, 2}, {1, 4, 3}, {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6},
                            {3, 4, 8}, {3, 8, 7}, {4, 1, 5}, {4, 5, 8}, {5, 6, 7}, {5, 7, 8}};
  for (int f = 0; f < (open ? 10 : 12); ++f) {
    const int* v = faces[f];
    text += "f " + QByteArray::number(v[0]) + " " + QByteArray::number(inward ? v[2] : v[1]) + " " +
            QByteArray::number(inward ? v[1] : v[2]) + "\n";
  }
  return text;
}

// One CT file declaring 50 000 frames of 65535 x 65535: 390.6 TiB of pixel data, refused.
void writeAbsurdDicom(const QString& path) {
  DcmFileFormat file;
  DcmDataset& ds = *file.getDataset();
  ds.putAndInsertString(DCM_SOPClassUID, UID_CTImageStorage);
  ds.putAndInsertString(DCM_SOPInstanceUID, "1.2.826.0.1.3680043.10.1003.1");
  ds.putAndInsertString(DCM_SeriesInstanceUID, "1.2.826.0.1.3680043.10.1003.2");
  ds.putAndInsertString(DCM_Modality, "CT");
  ds.putAndInsertUint16(DCM_Rows, 65535);
  ds.putAndInsertUint16(DCM_Columns, 65535);
  ds.putAndInsertString(DCM_NumberOfFrames, "50000");
  ds.putAndInsertUint16(DCM_SamplesPerPixel, 1);
  ds.putAndInsertString(DCM_PhotometricInterpretation, "MONOCHROME2");
  ds.putAndInsertUint16(DCM_BitsAllocated, 16);
  ds.putAndInsertUint16(DCM_BitsStored, 16);
  ds.putAndInsertUint16(DCM_HighBit, 15);
  ds.putAndInsertUint16(DCM_PixelRepresentation, 1);
  std::vector<Uint16> body(1024, 7);
  ds.putAndInsertUint16Array(DCM_PixelData, body.data(), static_cast<unsigned long>(body.size()));
  QVERIFY(file.saveFile(path.toStdString().c_str(), EXS_LittleEndianExplicit).good());
}

bool mentionsAnImpossibleFigure(const QString& text) {
  static const QRegularExpression notANumber(QStringLiteral("\\b-?nan\\b|\\binf\\b"),
                                             QRegularExpression::CaseInsensitiveOption);
  return text.contains(QStringLiteral("-9223372036854775808")) || text.contains(notANumber) ||
         text.contains(QStringLiteral("volume -"));
}

// The share of pixels that differ from the top-left one: 0 for a blank image.
double shareUnlikeTheCorner(const QImage& image) {
  const QRgb corner = image.pixel(0, 0);
  qint64 unlike = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) unlike += image.pixel(x, y) != corner ? 1 : 0;
  }
  return static_cast<double>(unlike) / (static_cast<double>(image.width()) * image.height());
}

// Only a missing GL 4.5 context skips a render test (render/OffscreenGlContext words it so).
bool lacksGl(const Run& run) {
  return run.err.contains(QStringLiteral("OpenGL context")) ||
         run.err.contains(QStringLiteral("OpenGL 4.5"));
}

// The JSON of a `--stats` file; empty when it cannot be read.
QJsonObject statsOf(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  return QJsonDocument::fromJson(file.readAll()).object();
}

}  // namespace

class CommandLineTest : public QObject {
  Q_OBJECT
 private slots:
  void printsTheVersion() {
    const Run run = runDiaphane({QStringLiteral("--version")});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    QVERIFY(run.out.startsWith(QStringLiteral("diaphane ")));
  }

  void describesTheDemoCaseAsJson() {
    const Run run = runDiaphane({QStringLiteral("info"), QStringLiteral("--json"), demoCase()});
    QCOMPARE(run.status, QProcess::NormalExit);
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    const QJsonArray all = QJsonDocument::fromJson(run.out.toUtf8()).array();
    QCOMPARE(all.size(), 1);
    const QJsonObject result = all.first().toObject();
    QCOMPARE(result.value(QStringLiteral("kind")).toString(), QStringLiteral("case"));
    const QJsonObject series = result.value(QStringLiteral("series")).toArray().first().toObject();
    const QJsonArray dims = series.value(QStringLiteral("dimensions")).toArray();
    QCOMPARE(dims.size(), 3);
    QCOMPARE(dims.at(0).toInt(), 122);
    QCOMPARE(series.value(QStringLiteral("indexToPatient")).toArray().size(), 4);
    const QJsonArray range = series.value(QStringLiteral("valueRange")).toArray();
    QVERIFY(range.at(0).toInt() <= -900);  // air in HU
    QVERIFY(result.value(QStringLiteral("segments")).toArray().size() >= 20);
  }

  void describesTheDemoCaseAsText() {
    const Run run = runDiaphane({QStringLiteral("info"), demoCase()});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    QVERIFY(run.out.contains(QStringLiteral("index->patient")));
    QVERIFY(run.out.contains(QStringLiteral("Liver"), Qt::CaseInsensitive));
  }

  void badInputExitsWithOneNamingTheFile() {
    QTemporaryDir dir;
    const QString bad = dir.filePath(QStringLiteral("garbage.nii"));
    QFile file(bad);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("definitely not an image");
    file.close();
    const QString missing = dir.filePath(QStringLiteral("missing.nrrd"));
    for (const QString& path : {bad, missing}) {
      const Run run = runDiaphane({QStringLiteral("info"), path});
      QCOMPARE(run.status, QProcess::NormalExit);
      QCOMPARE(run.exitCode, 1);
      QVERIFY2(run.err.contains(QFileInfo(path).fileName()), qPrintable(run.err));
    }
  }

  void usageErrorExitsWithTwo() { QCOMPARE(runDiaphane({QStringLiteral("info")}).exitCode, 2); }

  // `diaphane mesure CASE` opened the window, and aborted (exit 134) without a display.
  void mistypedCommandIsAUsageErrorListingTheCommands() {
    for (const QString& first :
         {QStringLiteral("mesure"), QStringLiteral("no-such-case.diaphane.json")}) {
      const Run run = runDiaphane({first, demoCase()}, withoutDisplay());
      QCOMPARE(run.status, QProcess::NormalExit);
      QCOMPARE(run.exitCode, 2);
      QVERIFY2(
          run.err.contains(QStringLiteral("'") + first + QStringLiteral("' is neither a command")),
          qPrintable(run.err));
      for (const QString& command :
           {QStringLiteral("info"), QStringLiteral("make-case"), QStringLiteral("render")}) {
        QVERIFY2(run.err.contains(QStringLiteral("diaphane ") + command), qPrintable(run.err));
      }
    }
  }

  // The window without a display: a clear error instead of Qt's abort (exit 134).
  void theWindowWithoutADisplayIsAClearError() {
    const Run run = runDiaphane({demoCase()}, withoutDisplay());
    QCOMPARE(run.status, QProcess::NormalExit);
    QCOMPARE(run.exitCode, 1);
    QVERIFY2(run.err.contains(QStringLiteral("no display")), qPrintable(run.err));
    QVERIFY2(run.err.contains(QStringLiteral("diaphane render")), qPrintable(run.err));
  }

  void helpNeedsNoDisplay() {
    const Run run = runDiaphane({QStringLiteral("--help")}, withoutDisplay());
    QCOMPARE(run.status, QProcess::NormalExit);
    QCOMPARE(run.exitCode, 0);
    QVERIFY(run.out.contains(QStringLiteral("diaphane info")));
  }

  // The demo folder holds its case file, its CT and its meshes: it once read as a mask folder,
  // one segment "Ct" with a volume of -9223372036854775808 mm3.
  void infoOnTheDemoFolderOpensItsCase() {
    const Run run = runDiaphane({QStringLiteral("info"), demoFolder()});
    QCOMPARE(run.status, QProcess::NormalExit);
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    QVERIFY2(run.out.contains(demoFolder() + QStringLiteral(": case")), qPrintable(run.out));
    QVERIFY2(run.out.contains(QStringLiteral("case file: ") + demoCase()), qPrintable(run.out));
    QVERIFY(run.out.contains(QStringLiteral("segment Liver")));
    QVERIFY2(!run.out.contains(QStringLiteral("segment Ct")), qPrintable(run.out));
    QVERIFY2(!mentionsAnImpossibleFigure(run.out), qPrintable(run.out));
  }

  void infoOnAFolderWithTwoCasesNamesThem() {
    QTemporaryDir dir;
    writeText(dir.filePath(QStringLiteral("a.diaphane.json")),
              R"({"format": "diaphane-case", "version": 1})");
    writeText(dir.filePath(QStringLiteral("b.diaphane.json")),
              R"({"format": "diaphane-case", "version": 1})");
    const Run run = runDiaphane({QStringLiteral("info"), dir.path()});
    QCOMPARE(run.status, QProcess::NormalExit);
    QCOMPARE(run.exitCode, 1);
    QVERIFY2(run.err.contains(dir.path()), qPrintable(run.err));
    QVERIFY2(run.err.contains(QStringLiteral("2 case files (a.diaphane.json, b.diaphane.json)")),
             qPrintable(run.err));
  }

  // A single refused file exited 0, said "file skipped: size-over-budget", and gave the size in
  // bytes (429483622500000).
  void infoOnARefusedDicomFileExitsWithOne() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("absurd.dcm"));
    writeAbsurdDicom(path);
    for (const bool json : {false, true}) {
      QStringList arguments{QStringLiteral("info"), path};
      if (json) arguments.insert(1, QStringLiteral("--json"));
      const Run run = runDiaphane(arguments);
      QCOMPARE(run.status, QProcess::NormalExit);
      QCOMPARE(run.exitCode, 1);
      const QString said = run.out + run.err;
      QVERIFY2(said.contains(QStringLiteral("absurd.dcm")), qPrintable(said));
      QVERIFY2(said.contains(QStringLiteral("390.6 TiB")), qPrintable(said));
      QVERIFY2(!said.contains(QStringLiteral("429483622500000")), qPrintable(said));
      QVERIFY2(!said.contains(QStringLiteral("file skipped")), qPrintable(said));
      QVERIFY2(!said.contains(QStringLiteral(": size-over-budget")), qPrintable(said));
      if (!json) continue;
      // What the file was taken for, beside the error, for a script that sorts failures.
      const QJsonObject result = QJsonDocument::fromJson(run.out.toUtf8()).array().at(0).toObject();
      QCOMPARE(result.value(QStringLiteral("kind")).toString(), QStringLiteral("dicom"));
      QVERIFY(!result.value(QStringLiteral("errorCode")).toString().isEmpty());
    }
  }

  // No figure from NaN or an overflowing cast, and never a negative volume.
  void infoGivesMeshVolumesAPersonCanTrust() {
    QTemporaryDir dir;
    const QString inward = dir.filePath(QStringLiteral("inward.obj"));
    const QString open = dir.filePath(QStringLiteral("open.obj"));
    writeText(inward, cubeObj(true, false));
    writeText(open, cubeObj(false, true));
    Run run = runDiaphane({QStringLiteral("info"), inward, open});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    QVERIFY2(run.out.contains(QStringLiteral("volume: 1 mm3 (triangles face inward)")),
             qPrintable(run.out));
    QVERIFY2(run.out.contains(QStringLiteral("volume: unknown (open surface)")),
             qPrintable(run.out));
    QVERIFY2(!mentionsAnImpossibleFigure(run.out), qPrintable(run.out));
    run = runDiaphane({QStringLiteral("info"), QStringLiteral("--json"), inward, open});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    const QJsonArray all = QJsonDocument::fromJson(run.out.toUtf8()).array();
    QCOMPARE(all.size(), 2);
    const QJsonObject closed = all.at(0).toObject().value(QStringLiteral("mesh")).toObject();
    QCOMPARE(closed.value(QStringLiteral("volumeMm3")).toDouble(), 1.0);
    QCOMPARE(closed.value(QStringLiteral("inwardFacing")).toBool(), true);
    const QJsonObject surface = all.at(1).toObject().value(QStringLiteral("mesh")).toObject();
    QVERIFY(surface.value(QStringLiteral("volumeMm3")).isNull());
    QCOMPARE(surface.value(QStringLiteral("volumeStatus")).toString(),
             QStringLiteral("open-surface"));
  }

  // Volume and MIP modes with no volume wrote a black image and exited 0. Refused before any GL
  // context is made, so this needs no display.
  void renderingTheVolumeWithoutOneIsAnError() {
    QTemporaryDir dir;
    const QString mesh = dir.filePath(QStringLiteral("cube.obj"));
    writeText(mesh, cubeObj(false, false));
    const QString image = dir.filePath(QStringLiteral("x.png"));
    for (const QString& mode : {QStringLiteral("volume"), QStringLiteral("mip")}) {
      const Run run = runDiaphane({QStringLiteral("render"), mesh, QStringLiteral("--mode"), mode,
                                   QStringLiteral("--out"), image},
                                  withoutDisplay());
      QCOMPARE(run.status, QProcess::NormalExit);
      QCOMPARE(run.exitCode, 1);
      QVERIFY2(run.err.contains(QStringLiteral("cube.obj")), qPrintable(run.err));
      QVERIFY2(
          run.err.contains(QStringLiteral("--mode ") + mode + QStringLiteral(" needs a volume")),
          qPrintable(run.err));
      QVERIFY(!QFile::exists(image));
    }
  }

  // `diaphane render` writes the PNG at the asked size and the statistics JSON (needs GL: the
  // test runs under xvfb-run with QT_QPA_PLATFORM=xcb, as every GL test here).
  void rendersTheDemoCaseHeadless() {
    QTemporaryDir dir;
    const QString image = dir.filePath(QStringLiteral("demo.png"));
    const QString stats = dir.filePath(QStringLiteral("stats.json"));
    const QString camera = dir.filePath(QStringLiteral("camera.json"));
    QFile cameraFile(camera);
    QVERIFY(cameraFile.open(QIODevice::WriteOnly));
    cameraFile.write(
        R"({"position": [0, -900, 40], "focalPoint": [0, 0, 0], "viewUp": [0, 0, 1], "viewAngle": 30})");
    cameraFile.close();
    for (const QString& cameraArgument : {QStringLiteral("left"), camera}) {
      const Run run = runDiaphane(
          {QStringLiteral("render"), demoCase(), QStringLiteral("--out"), image,
           QStringLiteral("--size"), QStringLiteral("64x36"), QStringLiteral("--mode"),
           QStringLiteral("hybrid"), QStringLiteral("--camera"), cameraArgument,
           QStringLiteral("--step"), QStringLiteral("2"), QStringLiteral("--stats"), stats});
      // Any failure but a missing context, GL errors in the frame among them, fails with the
      // command's message.
      if (lacksGl(run)) QSKIP(qPrintable(run.err));
      QVERIFY2(run.exitCode == 0, qPrintable(run.err));
      const QImage rendered(image);
      QCOMPARE(rendered.size(), QSize(64, 36));
      QFile statsFile(stats);
      QVERIFY(statsFile.open(QIODevice::ReadOnly));
      const QJsonObject json = QJsonDocument::fromJson(statsFile.readAll()).object();
      QCOMPARE(json.value(QStringLiteral("glErrors")).toInt(-1), 0);
      QCOMPARE(json.value(QStringLiteral("stepMm")).toDouble(), 2.0);
      QVERIFY(json.value(QStringLiteral("fragments")).toInt() > 0);
      // The demo has translucent segments, so its one frame builds lists: neither saving applies.
      QCOMPARE(json.value(QStringLiteral("opaqueSurfacesOnly")).toBool(true), false);
      QCOMPARE(json.value(QStringLiteral("listsReused")).toBool(true), false);
      QCOMPARE(json.value(QStringLiteral("localSortCapacity")).toInt(), 64);
    }
  }

  // --mesh-detail draws coarser levels of the demo's closed meshes, and says so in the stats;
  // without it every triangle is drawn.
  void renderDrawsMeshLevelsOnRequest() {
    QTemporaryDir dir;
    const QString image = dir.filePath(QStringLiteral("demo.png"));
    std::vector<double> triangles;
    std::vector<int> coarser;
    for (const QString& detail : {QStringLiteral("0"), QStringLiteral("2")}) {
      const QString stats = dir.filePath(QStringLiteral("stats-%1.json").arg(detail));
      const Run run =
          runDiaphane({QStringLiteral("render"), demoCase(), QStringLiteral("--out"), image,
                       QStringLiteral("--size"), QStringLiteral("96x54"), QStringLiteral("--mode"),
                       QStringLiteral("meshes"), QStringLiteral("--mesh-detail"), detail,
                       QStringLiteral("--stats"), stats});
      if (lacksGl(run)) QSKIP(qPrintable(run.err));
      QVERIFY2(run.exitCode == 0, qPrintable(run.err));
      const QJsonObject json = statsOf(stats);
      QVERIFY(!json.isEmpty());
      triangles.push_back(json.value(QStringLiteral("trianglesDrawn")).toDouble());
      coarser.push_back(json.value(QStringLiteral("segmentsCoarser")).toInt(-1));
    }
    QCOMPARE(triangles.front(), 211552.0);  // the demo's 40 meshes
    QCOMPARE(coarser.front(), 0);
    QVERIFY2(triangles.back() < 0.5 * triangles.front(),
             qPrintable(QString::number(triangles.back())));
    QVERIFY(coarser.back() > 0);
  }

  // --preintegrated changes the integrator, says so in the stats, and changes the image.
  void renderPreintegratesOnRequest() {
    QTemporaryDir dir;
    std::vector<QImage> images;
    for (const bool preintegrated : {false, true}) {
      const QString image = dir.filePath(QStringLiteral("volume-%1.png").arg(preintegrated));
      const QString stats = dir.filePath(QStringLiteral("stats-%1.json").arg(preintegrated));
      QStringList arguments{QStringLiteral("render"),  demoCase(),
                            QStringLiteral("--out"),   image,
                            QStringLiteral("--size"),  QStringLiteral("64x36"),
                            QStringLiteral("--mode"),  QStringLiteral("volume"),
                            QStringLiteral("--stats"), stats};
      if (preintegrated) arguments << QStringLiteral("--preintegrated");
      const Run run = runDiaphane(arguments);
      if (lacksGl(run)) QSKIP(qPrintable(run.err));
      QVERIFY2(run.exitCode == 0, qPrintable(run.err));
      const QJsonObject json = statsOf(stats);
      QCOMPARE(json.value(QStringLiteral("preintegrated")).toBool(!preintegrated), preintegrated);
      images.emplace_back(image);
    }
    QVERIFY(images.front() != images.back());
  }

  // The demo folder once rendered as a mask folder without a volume: a black image, exit 0.
  void rendersTheDemoFolderVolume() {
    QTemporaryDir dir;
    const QString image = dir.filePath(QStringLiteral("volume.png"));
    const Run run = runDiaphane({QStringLiteral("render"), demoFolder(), QStringLiteral("--mode"),
                                 QStringLiteral("volume"), QStringLiteral("--size"),
                                 QStringLiteral("64x36"), QStringLiteral("--step"),
                                 QStringLiteral("2"), QStringLiteral("--out"), image});
    if (lacksGl(run)) QSKIP(qPrintable(run.err));
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    const QImage rendered(image);
    QCOMPARE(rendered.size(), QSize(64, 36));
    QVERIFY2(shareUnlikeTheCorner(rendered) > 0.05, "the volume image is blank");
  }

  void renderRefusesBadOptions() {
    for (const QStringList& bad :
         {QStringList{QStringLiteral("--mode"), QStringLiteral("xray")},
          QStringList{QStringLiteral("--size"), QStringLiteral("12")},
          QStringList{QStringLiteral("--camera"), QStringLiteral("upside")},
          QStringList{QStringLiteral("--step"), QStringLiteral("0")},
          QStringList{QStringLiteral("--mesh-detail"), QStringLiteral("-1")},
          QStringList{QStringLiteral("--mesh-detail"), QStringLiteral("half")}}) {
      const Run run =
          runDiaphane(QStringList{QStringLiteral("render"), demoCase(), QStringLiteral("--out"),
                                  QStringLiteral("/nonexistent/x.png")} +
                      bad);
      QCOMPARE(run.exitCode, 2);
      QVERIFY2(run.err.contains(bad.first()), qPrintable(run.err));
    }
  }
};

QTEST_GUILESS_MAIN(CommandLineTest)  // QImage reads PNG without a display
#include "CommandLineTest.moc"
