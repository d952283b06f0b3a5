// The runtime probe with the real Khronos loader (Debian's libopenxr-loader1):
// - with no runtime installed it answers NoRuntime with XR_ERROR_RUNTIME_UNAVAILABLE, and the
//   loader, which prints its errors to stderr by default, prints nothing;
// - with the test double of a runtime it answers Available.
#include <unistd.h>
#include <QTemporaryDir>
#include <QtTest>
#include <cstdio>

#include "XrTestRuntime.h"
#include "xr/OpenXrRuntimeProbe.h"

using namespace diaphane;
using diaphane::xr::XrAvailability;

namespace {

// What `work` writes to this process's stderr (file descriptor 2, which the loader uses).
template <typename Work>
QByteArray stderrOf(Work&& work) {
  std::fflush(stderr);
  FILE* capture = std::tmpfile();
  const int saved = dup(2);
  dup2(fileno(capture), 2);
  work();
  std::fflush(stderr);
  dup2(saved, 2);
  close(saved);
  std::rewind(capture);
  QByteArray written;
  char buffer[4096];
  std::size_t count = 0;
  while ((count = std::fread(buffer, 1, sizeof buffer, capture)) > 0)
    written.append(buffer, static_cast<qsizetype>(count));
  std::fclose(capture);
  return written;
}

}  // namespace

class OpenXrRuntimeProbeTest : public QObject {
  Q_OBJECT
  QTemporaryDir folder_;

 private slots:
  void initTestCase() {
    // As a user starts it: neither verbose nor with loader logging asked for.
    qunsetenv("DIAPHANE_VERBOSE");
    qunsetenv("XR_LOADER_DEBUG");
  }

  void withNoRuntimeTheProbeSaysSoAndTheLoaderIsQuiet() {
    test::selectNoXrRuntime(folder_);
    XrAvailability availability;
    const QByteArray printed = stderrOf([&] { availability = xr::OpenXrRuntimeProbe::probe(); });
    QCOMPARE(availability.state, XrAvailability::State::NoRuntime);
    QCOMPARE(QString::fromStdString(availability.detail),
             QStringLiteral("XR_ERROR_RUNTIME_UNAVAILABLE"));
    QVERIFY2(printed.isEmpty(), printed.constData());
    // Asked again (the View menu asks again while no runtime was found), the same, and still quiet.
    const QByteArray again = stderrOf([&] { availability = xr::OpenXrRuntimeProbe::probe(); });
    QCOMPARE(availability.state, XrAvailability::State::NoRuntime);
    QVERIFY2(again.isEmpty(), again.constData());
  }

  void aRuntimeWithOpenGlIsAvailable() {
    QString error;
    QVERIFY2(test::selectTestXrRuntime(error) != nullptr, qPrintable(error));
    const XrAvailability availability = xr::OpenXrRuntimeProbe::probe();
    QCOMPARE(availability.state, XrAvailability::State::Available);
    QVERIFY(availability.available());
  }
};

QTEST_APPLESS_MAIN(OpenXrRuntimeProbeTest)
#include "OpenXrRuntimeProbeTest.moc"
