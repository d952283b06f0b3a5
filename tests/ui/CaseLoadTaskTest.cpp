// Loading runs in a worker thread: the GUI thread's event loop keeps turning while a real DICOM
// series loads, and a cancel ends the load with LoadError(Cancelled) soon after, without a case.
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTimer>
#include <QtTest>
#include <memory>

#include "TestData.h"
#include "model/Case.h"
#include "ui/CaseLoadTask.h"

using diaphane::Case;
using diaphane::Diagnostic;
using diaphane::DiagnosticCode;
using diaphane::ui::CaseLoadTask;

namespace {

// The longest the GUI thread waited between two turns of a 5 ms timer while `done` was false.
struct EventLoopWatch {
  QElapsedTimer sinceLastTick;
  qint64 longestGapMs = 0;
  int ticks = 0;
};

const QString kSeries = QStringLiteral("philips-head-phantom-ct/series");

}  // namespace

class CaseLoadTaskTest : public QObject {
  Q_OBJECT

 private:
  // Runs the event loop until the task reports, ticking a timer to measure the gaps.
  static EventLoopWatch runUntilDone(CaseLoadTask& task, bool& done, int timeoutMs) {
    EventLoopWatch watch;
    QTimer ticker;
    ticker.setInterval(5);
    QObject::connect(&ticker, &QTimer::timeout, [&watch] {
      watch.longestGapMs = std::max(watch.longestGapMs, watch.sinceLastTick.restart());
      ++watch.ticks;
    });
    watch.sinceLastTick.start();
    ticker.start();
    QElapsedTimer total;
    total.start();
    while (!done && total.elapsed() < timeoutMs)
      QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    ticker.stop();
    (void)task.wait(timeoutMs);
    return watch;
  }

 private slots:
  void theWindowStaysResponsiveWhileASeriesLoads() {
    DIAPHANE_REQUIRE_SHARED_DATA();
    CaseLoadTask task({QString::fromStdString(diaphane::test::sharedPath(kSeries))});
    bool done = false;
    std::shared_ptr<Case> loaded;
    int lastPercent = -1;
    connect(&task, &CaseLoadTask::loaded, this,
            [&](std::shared_ptr<Case> result, std::vector<Diagnostic>) {
              loaded = std::move(result);
              done = true;
            });
    connect(&task, &CaseLoadTask::failed, this, [&](const Diagnostic&) { done = true; });
    connect(&task, &CaseLoadTask::progressed, this, [&](int percent) { lastPercent = percent; });
    QElapsedTimer clock;
    clock.start();
    task.start();
    const EventLoopWatch watch = runUntilDone(task, done, 60000);
    const qint64 loadMs = clock.elapsed();
    QVERIFY2(loaded != nullptr, "the series did not load");
    QVERIFY(loaded->volume != nullptr);
    QVERIFY(lastPercent > 0);
    // A load on the GUI thread would leave one gap as long as the load itself.
    qInfo("load %lld ms, longest gap of the GUI thread %lld ms, %d timer turns", loadMs,
          watch.longestGapMs, watch.ticks);
    QVERIFY2(watch.longestGapMs < std::min<qint64>(250, std::max<qint64>(loadMs / 2, 20)),
             qPrintable(QStringLiteral("longest gap %1 ms of a %2 ms load")
                            .arg(watch.longestGapMs)
                            .arg(loadMs)));
    QVERIFY(watch.ticks > 0);
  }

  void cancelEndsTheLoadWithoutACase() {
    DIAPHANE_REQUIRE_SHARED_DATA();
    CaseLoadTask task({QString::fromStdString(diaphane::test::sharedPath(kSeries))});
    bool done = false;
    bool loaded = false;
    DiagnosticCode code = DiagnosticCode::Malformed;
    connect(&task, &CaseLoadTask::loaded, this,
            [&](std::shared_ptr<Case>, std::vector<Diagnostic>) {
              loaded = true;
              done = true;
            });
    connect(&task, &CaseLoadTask::failed, this, [&](const Diagnostic& error) {
      code = error.code;
      done = true;
    });
    // Cancel as soon as the first progress arrives, so that the load is surely under way.
    QElapsedTimer sinceCancel;
    connect(&task, &CaseLoadTask::progressed, &task, [&] {
      if (!sinceCancel.isValid()) {
        sinceCancel.start();
        task.cancel();
      }
    });
    task.start();
    (void)runUntilDone(task, done, 60000);
    QVERIFY(done);
    QVERIFY2(!loaded, "a cancelled load still delivered a case");
    QCOMPARE(code, DiagnosticCode::Cancelled);
    QVERIFY(sinceCancel.isValid());
    QVERIFY2(sinceCancel.elapsed() < 2000,
             qPrintable(QString::number(sinceCancel.elapsed()) + " ms after cancel"));
  }
};

QTEST_MAIN(CaseLoadTaskTest)
#include "CaseLoadTaskTest.moc"
