// No work is lost to a crash, and no data to the autosave. A real session (ui_AutosaveChild:
// the window on the demo case, edited with its own widgets) is killed with SIGKILL once its
// autosave is written; the next window offers the work, and restoring brings back exactly the
// edited visual state as unsaved changes on top of the case as saved, with undo and redo working.
// Discarding removes the autosave, a clean quit leaves none, a second instance never takes the
// autosave of one still running, a damaged autosave or one whose data is gone is reported and set
// aside, and opening, editing, autosaving, saving elsewhere and quitting leaves every source file's
// bytes and modification time as they were.
#include <signal.h>

#include <QCryptographicHash>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>
#include <filesystem>
#include <fstream>
#include <map>

#include "TestData.h"
#include "io/CaseFile.h"
#include "model/Diagnostics.h"
#include "ui/CaseAutosave.h"
#include "ui/MainWindow.h"

using diaphane::Case;
using diaphane::CaseFile;
using diaphane::VisualState;
using diaphane::ui::CaseAutosave;
using diaphane::ui::MainWindow;
namespace fs = std::filesystem;

namespace {

constexpr int kLoadTimeoutMs = 180000;

QString demoCase() {
  return QString::fromStdString(diaphane::test::repoPath("data/demo/demo.diaphane.json"));
}

std::string readText(const QString& path) {
  std::ifstream stream(path.toStdString(), std::ios::binary);
  return {std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
}

Case readManifest(const QString& path) {
  diaphane::Diagnostics ignored;
  return CaseFile::readManifest(path.toStdString(), ignored);
}

// Everything in the autosave folder, hidden temporaries and the damaged/ folder included.
QStringList autosaveEntries() {
  return QDir(CaseAutosave::folder())
      .entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot);
}

// A Diaphane session in another process (see AutosaveChild.cpp).
class ChildSession {
 public:
  ~ChildSession() {
    if (process_.state() != QProcess::NotRunning) killHard();
  }

  // Starts it and waits until its autosave holds its edits; false with why() otherwise.
  bool start(const QString& mode, const QString& expectedPath) {
    process_.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    process_.start(QStringLiteral(DIAPHANE_AUTOSAVE_CHILD), {mode, expectedPath});
    QDeadlineTimer deadline(kLoadTimeoutMs);
    while (!deadline.hasExpired()) {
      if (process_.canReadLine()) {
        const QString line = QString::fromLocal8Bit(process_.readLine()).trimmed();
        if (line.startsWith(QStringLiteral("AUTOSAVED "))) {
          autosavePath_ = line.mid(10);
          return true;
        }
        why_ += line + QLatin1Char('\n');
        continue;
      }
      if (process_.state() == QProcess::NotRunning && !process_.waitForStarted(0)) break;
      process_.waitForReadyRead(1000);
    }
    why_ += QStringLiteral("no autosave from the child session");
    return false;
  }

  // kill -9: no handler, no destructor, no clean-up runs in the child.
  void killHard() {
    ::kill(static_cast<pid_t>(process_.processId()), SIGKILL);
    process_.waitForFinished(30000);
  }

  bool waitForExit() { return process_.waitForFinished(60000); }
  [[nodiscard]] QProcess::ExitStatus exitStatus() const { return process_.exitStatus(); }
  [[nodiscard]] int exitCode() const { return process_.exitCode(); }
  [[nodiscard]] QString autosavePath() const { return autosavePath_; }
  [[nodiscard]] QString why() const { return why_; }

 private:
  QProcess process_;
  QString autosavePath_;
  QString why_;
};

// Answers each message box the window shows by pressing the button of the given object name, or
// the box's default button when it has none of that name (a warning's OK); remembers their texts.
class DialogAnswerer {
 public:
  explicit DialogAnswerer(QString buttonName) : buttonName_(std::move(buttonName)) {
    QObject::connect(&timer_, &QTimer::timeout, [this] { answer(); });
    timer_.start(20);
  }
  [[nodiscard]] const QStringList& seen() const { return seen_; }

 private:
  void answer() {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (box == nullptr || !box->isVisible()) return;
    seen_.append(box->text());
    QAbstractButton* button = box->findChild<QPushButton*>(buttonName_);
    if (button == nullptr) button = box->defaultButton();
    if (button == nullptr) button = box->button(QMessageBox::Ok);
    if (button != nullptr) button->click();
  }

  QString buttonName_;
  QTimer timer_;
  QStringList seen_;
};

// Each file's SHA-256 and modification time (to the nanosecond), by path, hidden files included.
std::map<std::string, std::pair<QByteArray, std::int64_t>> fingerprint(const fs::path& folder) {
  std::map<std::string, std::pair<QByteArray, std::int64_t>> result;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    if (!entry.is_regular_file()) continue;
    const QByteArray bytes =
        QByteArray::fromStdString(readText(QString::fromStdString(entry.path().string())));
    result[entry.path().string()] = {QCryptographicHash::hash(bytes, QCryptographicHash::Sha256),
                                     entry.last_write_time().time_since_epoch().count()};
  }
  return result;
}

void drag(QSlider* slider, const std::vector<int>& values) {
  slider->setSliderDown(true);
  for (const int value : values) slider->setValue(value);
  slider->setSliderDown(false);
}

}  // namespace

class AutosaveRecoveryGLTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(dataHome_.isValid());
    // The child sessions inherit this, and the names below are theirs too: one autosave folder.
    qputenv("XDG_DATA_HOME", dataHome_.path().toLocal8Bit());
    QCoreApplication::setOrganizationName(QStringLiteral("Diaphane"));
    QCoreApplication::setApplicationName(QStringLiteral("DiaphaneAutosaveTest"));
    QVERIFY(CaseAutosave::folder().startsWith(dataHome_.path()));
  }

  void init() { QDir(CaseAutosave::folder()).removeRecursively(); }

  void aKilledSessionIsRestoredExactlyAndUndoable() {
    QTemporaryDir work;
    const QString expectedPath = work.filePath(QStringLiteral("expected.diaphane.json"));
    {
      ChildSession child;
      QVERIFY2(child.start(QStringLiteral("crash"), expectedPath), qPrintable(child.why()));
      const QString autosave = child.autosavePath();
      QVERIFY(QFile::exists(autosave));
      QVERIFY(autosave.startsWith(QDir(CaseAutosave::folder()).canonicalPath()));
      {  // A second instance while the first runs: nothing offered, nothing taken.
        const DialogAnswerer answerer(QStringLiteral("discardAutosave"));
        MainWindow other;
        QVERIFY(!other.offerRecovery());
        QVERIFY(answerer.seen().isEmpty());
        QVERIFY(QFile::exists(autosave));
      }
      child.killHard();
      QCOMPARE(child.exitStatus(), QProcess::CrashExit);
      QVERIFY(QFile::exists(autosave));
    }
    const Case expected = readManifest(expectedPath);
    {
      MainWindow window;
      window.show();
      const DialogAnswerer answerer(QStringLiteral("restoreAutosave"));
      QSignalSpy loaded(&window, &MainWindow::loadFinished);
      QVERIFY(window.offerRecovery());
      QCOMPARE(answerer.seen().size(), 1);
      QVERIFY2(answerer.seen().first().contains(QStringLiteral("Abdomen CT")),
               qPrintable(answerer.seen().first()));
      QVERIFY(loaded.wait(kLoadTimeoutMs) && loaded.first().first().toBool());

      const VisualState& restored = window.currentCase()->visualState;
      QVERIFY(restored == expected.visualState);
      QCOMPARE(CaseFile::toJson(*window.currentCase(), expectedPath.toStdString()),
               readText(expectedPath));
      // The child's edits, so that the two are not merely equal defaults.
      QCOMPARE(restored.renderMode, diaphane::RenderMode::VolumeOnly);
      QCOMPARE(restored.windowing.level, 150.0);
      QCOMPARE(restored.segments.at(3).opacity, 0.45F);
      QVERIFY(restored.camera.has_value());

      // Unsaved work on the user's own case file, which a save would write and nothing else has.
      QVERIFY(window.isWindowModified());
      QCOMPARE(window.caseFilePath(), demoCase());
      // The dead session's files went once this session's autosave held the work.
      QCOMPARE(autosaveEntries().filter(QStringLiteral(".diaphane.json")).size(), 2);
      QVERIFY(QFile::exists(window.autosave()->path()));

      // Undo goes back to the case as saved, redo to the recovered work.
      const Case saved = readManifest(demoCase());
      QCOMPARE(window.undoStack()->count(), 1);
      window.undoStack()->undo();
      QVERIFY(window.currentCase()->visualState == saved.visualState);
      QVERIFY(!window.isWindowModified());
      QVERIFY(!QFile::exists(window.autosave()->path()));
      window.undoStack()->redo();
      QVERIFY(window.currentCase()->visualState == expected.visualState);
    }
    QCOMPARE(autosaveEntries(), QStringList());
  }

  void discardingRemovesTheAutosave() {
    QTemporaryDir work;
    ChildSession child;
    QVERIFY2(child.start(QStringLiteral("crash"),
                         work.filePath(QStringLiteral("expected.diaphane.json"))),
             qPrintable(child.why()));
    child.killHard();
    QVERIFY(!autosaveEntries().isEmpty());
    MainWindow window;
    window.show();
    const DialogAnswerer answerer(QStringLiteral("discardAutosave"));
    QVERIFY(!window.offerRecovery());
    QCOMPARE(answerer.seen().size(), 1);
    QCOMPARE(window.currentCase(), nullptr);
    QCOMPARE(autosaveEntries(), QStringList());
  }

  void aCleanQuitLeavesNoAutosave() {
    QTemporaryDir work;
    ChildSession child;
    QVERIFY2(child.start(QStringLiteral("quit"),
                         work.filePath(QStringLiteral("expected.diaphane.json"))),
             qPrintable(child.why()));
    QVERIFY(child.waitForExit());
    QCOMPARE(child.exitStatus(), QProcess::NormalExit);
    QCOMPARE(child.exitCode(), 0);
    QCOMPARE(autosaveEntries(), QStringList());
    const DialogAnswerer answerer(QStringLiteral("restoreAutosave"));
    MainWindow window;
    QVERIFY(!window.offerRecovery());
    QVERIFY(answerer.seen().isEmpty());
  }

  void aDamagedAutosaveIsReportedAndSetAside() {
    QVERIFY(QDir().mkpath(CaseAutosave::folder()));
    const QString damaged = CaseAutosave::folder() + QStringLiteral("/1-0badf00d.diaphane.json");
    const std::string bytes = "{\"format\": \"diaphane-case\", \"version\": 1, \"segments\": [tru";
    std::ofstream(damaged.toStdString(), std::ios::binary) << bytes;
    MainWindow window;
    window.show();
    {
      const DialogAnswerer answerer(QStringLiteral("restoreAutosave"));
      QVERIFY(!window.offerRecovery());
      QCOMPARE(answerer.seen().size(), 1);
      QVERIFY2(answerer.seen().first().contains(QStringLiteral("1-0badf00d.diaphane.json")),
               qPrintable(answerer.seen().first()));
    }
    QCOMPARE(window.currentCase(), nullptr);
    QCOMPARE(autosaveEntries(), QStringList{QStringLiteral("damaged")});
    QCOMPARE(readText(CaseAutosave::folder() + QStringLiteral("/damaged/1-0badf00d.diaphane.json")),
             bytes);
    const DialogAnswerer answerer(QStringLiteral("restoreAutosave"));
    QVERIFY(!window.offerRecovery());  // set aside: not offered again
    QVERIFY(answerer.seen().isEmpty());
  }

  void anAutosaveWhoseDataIsGoneIsReportedAndSetAside() {
    QTemporaryDir gone;
    Case lost;
    lost.name = "Moved case";
    lost.volumeSource.path = gone.filePath(QStringLiteral("ct.nii.gz")).toStdString();
    QVERIFY(QDir().mkpath(CaseAutosave::folder()));
    const QString autosave = CaseAutosave::folder() + QStringLiteral("/2-0badf00d.diaphane.json");
    CaseFile::write(lost, autosave.toStdString());
    MainWindow window;
    window.show();
    const DialogAnswerer answerer(QStringLiteral("restoreAutosave"));
    QSignalSpy loaded(&window, &MainWindow::loadFinished);
    QVERIFY(window.offerRecovery());  // it reads, so it is offered, and its loading fails
    QVERIFY(loaded.wait(kLoadTimeoutMs));
    QVERIFY(!loaded.first().first().toBool());
    QTRY_COMPARE(answerer.seen().size(), 2);  // the question, then why it failed
    QVERIFY2(answerer.seen().last().contains(QStringLiteral("ct.nii.gz")),
             qPrintable(answerer.seen().last()));
    QCOMPARE(window.currentCase(), nullptr);
    QCOMPARE(autosaveEntries(), QStringList{QStringLiteral("damaged")});
    QVERIFY(QFile::exists(CaseAutosave::folder() +
                          QStringLiteral("/damaged/2-0badf00d.diaphane.json")));
  }

  // At a start that would have opened the demo case, a restore that fails must still end with
  // the demo case open, not an empty window.
  void aFailedRecoveryOpensWhatTheStartWouldHave() {
    QTemporaryDir gone;
    Case lost;
    lost.name = "Moved case";
    lost.volumeSource.path = gone.filePath(QStringLiteral("ct.nii.gz")).toStdString();
    QVERIFY(QDir().mkpath(CaseAutosave::folder()));
    CaseFile::write(
        lost, (CaseAutosave::folder() + QStringLiteral("/3-0badf00d.diaphane.json")).toStdString());
    MainWindow window;
    window.show();
    const DialogAnswerer answerer(QStringLiteral("restoreAutosave"));
    QSignalSpy loaded(&window, &MainWindow::loadFinished);
    QVERIFY(window.offerRecovery({demoCase()}));
    QTRY_COMPARE_WITH_TIMEOUT(loaded.size(), 2, kLoadTimeoutMs);
    QVERIFY(!loaded.at(0).first().toBool());
    QVERIFY(loaded.at(1).first().toBool());
    QVERIFY(window.currentCase() != nullptr);
    QCOMPARE(window.caseFilePath(), demoCase());
    QCOMPARE(autosaveEntries(), QStringList{QStringLiteral("damaged")});
  }

  void sourceDataIsNeverModified() {
    QTemporaryDir work;
    const fs::path caseFolder = fs::path(work.path().toStdString()) / "demo";
    fs::copy(diaphane::test::repoPath("data/demo"), caseFolder, fs::copy_options::recursive);
    const QString caseFile = QString::fromStdString((caseFolder / "demo.diaphane.json").string());
    const auto before = fingerprint(caseFolder);
    QVERIFY(before.size() >= 20);
    const QString savedElsewhere = work.filePath(QStringLiteral("elsewhere/saved.diaphane.json"));
    QVERIFY(QDir().mkpath(work.filePath(QStringLiteral("elsewhere"))));
    {
      MainWindow window;
      window.autosave()->setDelay(100);
      window.show();
      QSignalSpy loaded(&window, &MainWindow::loadFinished);
      window.openPaths({caseFile}, true);
      QVERIFY(loaded.wait(kLoadTimeoutMs) && loaded.first().first().toBool());
      auto* width = window.findChild<QSlider*>(QStringLiteral("windowWidth"));
      QVERIFY(width != nullptr);
      QSignalSpy autosaved(window.autosave(), &CaseAutosave::written);
      drag(width, {500, 700});
      QVERIFY(autosaved.wait(10000));
      QVERIFY(QFile::exists(window.autosave()->path()));
      QVERIFY(readManifest(window.autosave()->path()).visualState ==
              window.currentCase()->visualState);
      QVERIFY(window.saveCaseTo(savedElsewhere));
      QVERIFY(!QFile::exists(window.autosave()->path()));
      QVERIFY(window.close());
    }
    QCOMPARE(fingerprint(caseFolder), before);
    QCOMPARE(readManifest(savedElsewhere).visualState.windowing.width, 700.0);
    QCOMPARE(autosaveEntries(), QStringList());
  }

 private:
  QTemporaryDir dataHome_;
};

QTEST_MAIN(AutosaveRecoveryGLTest)
#include "AutosaveRecoveryGLTest.moc"
