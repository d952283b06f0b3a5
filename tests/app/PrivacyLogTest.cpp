// What Diaphane prints (stdout and stderr of the GUI, `render` and `info`) holds no patient name,
// patient ID, birth date or DICOM UID, on the demo case and on real DICOM files that carry a
// patient's identity; series are named by their hashed UidLabel. Two series in one folder make
// the loader warn which one it chose, the message most likely to leak a UID.
#include <dcmtk/dcmdata/dctk.h>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <string>
#include <vector>

#include "TestData.h"
#include "util/UidLabel.h"

namespace {

QString demoCase() {
  return QString::fromStdString(diaphane::test::repoPath("data/demo/demo.diaphane.json"));
}

const QStringList kDicomFiles = {
    QStringLiteral("pydicom-testfiles/src/pydicom/data/test_files/CT_small.dcm"),
    QStringLiteral("pydicom-testfiles/src/pydicom/data/test_files/MR_small.dcm")};

// Every identifying value of a file: patient name (and its components), IDs, birth date, UIDs.
std::vector<std::string> identifyingValues(const std::string& path) {
  DcmFileFormat file;
  if (file.loadFile(path.c_str()).bad()) return {};
  DcmDataset& dataset = *file.getDataset();
  std::vector<std::string> values;
  for (const DcmTagKey& tag :
       {DCM_PatientName, DCM_PatientID, DCM_PatientBirthDate, DCM_RETIRED_OtherPatientIDs,
        DCM_StudyInstanceUID, DCM_SeriesInstanceUID, DCM_SOPInstanceUID, DCM_StudyID,
        DCM_AccessionNumber}) {
    OFString value;
    if (dataset.findAndGetOFStringArray(tag, value).good() && value.length() >= 3)
      values.emplace_back(value.c_str());
  }
  OFString name;
  if (dataset.findAndGetOFString(DCM_PatientName, name).good()) {
    std::string text(name.c_str());
    for (std::size_t start = 0; start <= text.size();) {
      const std::size_t end = std::min(text.find('^', start), text.size());
      if (end - start >= 3) values.push_back(text.substr(start, end - start));
      start = end + 1;
    }
  }
  return values;
}

struct Run {
  int exitCode = -1;
  QString output;  // stdout and stderr together
};

Run runDiaphane(const QStringList& arguments) {
  QProcess process;
  process.setProcessChannelMode(QProcess::MergedChannels);
  process.start(QStringLiteral(DIAPHANE_EXECUTABLE), arguments);
  Run run;
  if (!process.waitForFinished(180000)) return run;
  run.exitCode = process.exitCode();
  run.output = QString::fromUtf8(process.readAll());
  return run;
}

}  // namespace

class PrivacyLogTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;

  // The runs a user makes: the GUI with a screenshot, a headless render, `info`.
  std::vector<Run> runEverything(const QString& input) {
    return {runDiaphane(
                {input, QStringLiteral("--screenshot"), dir_.filePath(QStringLiteral("gui.png"))}),
            runDiaphane({QStringLiteral("render"), input, QStringLiteral("--out"),
                         dir_.filePath(QStringLiteral("r.png")), QStringLiteral("--size"),
                         QStringLiteral("64x36")}),
            runDiaphane({QStringLiteral("info"), input})};
  }

  static void verifyNoneIn(const std::vector<Run>& runs, const std::vector<std::string>& values) {
    for (const Run& run : runs) {
      QVERIFY2(run.exitCode == 0, qPrintable(run.output));
      for (const std::string& value : values) {
        QVERIFY2(!run.output.contains(QString::fromStdString(value)),
                 "the output holds an identifying value of the input (not printed here)");
      }
    }
  }

 private slots:
  // The GUI runs record recent files and may autosave: into folders of the test, not the
  // settings and data of whoever runs it (and their settings, a language say, do not reach it).
  void initTestCase() {
    QVERIFY(dir_.isValid());
    qputenv("XDG_CONFIG_HOME", dir_.filePath(QStringLiteral("config")).toLocal8Bit());
    qputenv("XDG_DATA_HOME", dir_.filePath(QStringLiteral("data")).toLocal8Bit());
  }

  void realDicomIdentityStaysOutOfTheOutput() {
    DIAPHANE_REQUIRE_SHARED_DATA();
    const QString folder = dir_.filePath(QStringLiteral("two-series"));
    QVERIFY(QDir().mkpath(folder));
    std::vector<std::string> values;
    std::vector<std::string> seriesUids;
    for (const QString& relative : kDicomFiles) {
      const QString source = QString::fromStdString(diaphane::test::sharedPath(relative));
      const QString copy = folder + QLatin1Char('/') + QFileInfo(source).fileName();
      QVERIFY(QFile::copy(source, copy));
      const std::vector<std::string> fileValues = identifyingValues(copy.toStdString());
      values.insert(values.end(), fileValues.begin(), fileValues.end());
      DcmFileFormat file;
      OFString uid;
      QVERIFY(file.loadFile(copy.toStdString().c_str()).good());
      QVERIFY(file.getDataset()->findAndGetOFString(DCM_SeriesInstanceUID, uid).good());
      seriesUids.emplace_back(uid.c_str());
    }
    QVERIFY2(values.size() >= 6, "the test files should carry a patient name, IDs and UIDs");

    const std::vector<Run> runs = runEverything(folder);
    verifyNoneIn(runs, values);
    // The GUI warns which of the two series it opened, by label; `info` lists both by label.
    QVERIFY2(runs[0].output.contains(QStringLiteral("2 series")), qPrintable(runs[0].output));
    bool chosenNamed = false;
    for (const std::string& uid : seriesUids) {
      const QString label = QString::fromStdString(diaphane::UidLabel::of(uid));
      chosenNamed = chosenNamed || runs[0].output.contains(label);
      QVERIFY2(runs[2].output.contains(label), qPrintable(runs[2].output));
    }
    QVERIFY2(chosenNamed, qPrintable(runs[0].output));
  }

  void theDemoCaseLogHoldsNoIdentity() {
    // The demo volume is NIfTI (no identity fields); its case file and segment names are public.
    // What must not appear is anything the loader would have taken from a DICOM header.
    const std::vector<Run> runs = runEverything(demoCase());
    for (const Run& run : runs) {
      QVERIFY2(run.exitCode == 0, qPrintable(run.output));
      for (const QString& field :
           {QStringLiteral("PatientName"), QStringLiteral("PatientID"), QStringLiteral("BirthDate"),
            QStringLiteral("Patient ID"), QStringLiteral("1.2.840.")}) {
        QVERIFY2(!run.output.contains(field, Qt::CaseInsensitive), qPrintable(field));
      }
    }
  }
};

QTEST_MAIN(PrivacyLogTest)
#include "PrivacyLogTest.moc"
