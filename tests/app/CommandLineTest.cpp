// `diaphane --version`, `diaphane info` on the demo case (text and JSON) and on bad input:
// exit code 0 for success, 1 for an input error with a message naming the file, never a crash.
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
    QCOMPARE(run.exitCode, 0);
    QVERIFY(run.out.startsWith(QStringLiteral("diaphane ")));
  }

  void describesTheDemoCaseAsJson() {
    const Run run = runDiaphane({QStringLiteral("info"), QStringLiteral("--json"), demoCase()});
    QCOMPARE(run.status, QProcess::NormalExit);
    QCOMPARE(run.exitCode, 0);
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
    QCOMPARE(run.exitCode, 0);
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
};

QTEST_GUILESS_MAIN(CommandLineTest)
#include "CommandLineTest.moc"
