// `diaphane --version`, `diaphane info` on the demo case (text and JSON) and on bad input:
// exit code 0 for success, 1 for an input error with a message naming the file, never a crash.
#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "TestData.h"

namespace {

struct Run {
  int exitCode = -1;
  QProcess::ExitStatus status = QProcess::CrashExit;
  QString out;
  QString err;
};

Run runDiaphane(const QStringList& arguments) {
  QProcess process;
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

  void usageErrorExitsWithTwo() {
    QCOMPARE(runDiaphane({QStringLiteral("info")}).exitCode, 2);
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
    cameraFile.write(R"({"position": [0, -900, 40], "focalPoint": [0, 0, 0], "viewUp": [0, 0, 1], "viewAngle": 30})");
    cameraFile.close();
    for (const QString& cameraArgument : {QStringLiteral("left"), camera}) {
      const Run run = runDiaphane({QStringLiteral("render"), demoCase(), QStringLiteral("--out"), image,
                                   QStringLiteral("--size"), QStringLiteral("64x36"), QStringLiteral("--mode"),
                                   QStringLiteral("hybrid"), QStringLiteral("--camera"), cameraArgument,
                                   QStringLiteral("--step"), QStringLiteral("2"), QStringLiteral("--stats"), stats});
      // Only a missing GL 4.5 context skips (render/OffscreenGlContext words it so); any other
      // failure, GL errors in the frame among them, fails with the command's message.
      if (run.err.contains(QStringLiteral("OpenGL context")) || run.err.contains(QStringLiteral("OpenGL 4.5")))
        QSKIP(qPrintable(run.err));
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

  void renderRefusesBadOptions() {
    for (const QStringList& bad : {QStringList{QStringLiteral("--mode"), QStringLiteral("xray")},
                                   QStringList{QStringLiteral("--size"), QStringLiteral("12")},
                                   QStringList{QStringLiteral("--camera"), QStringLiteral("upside")},
                                   QStringList{QStringLiteral("--step"), QStringLiteral("0")}}) {
      const Run run = runDiaphane(QStringList{QStringLiteral("render"), demoCase(), QStringLiteral("--out"),
                                              QStringLiteral("/nonexistent/x.png")} + bad);
      QCOMPARE(run.exitCode, 2);
      QVERIFY2(run.err.contains(bad.first()), qPrintable(run.err));
    }
  }
};

QTEST_GUILESS_MAIN(CommandLineTest)  // QImage reads PNG without a display
#include "CommandLineTest.moc"
