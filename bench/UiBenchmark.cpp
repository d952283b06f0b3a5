// diaphane-bench-ui: scripted drags through the real widgets of the workstation, and what the
// user waits for. For each case (the demo; the Philips head series; the same with its skull as
// an opaque surface of 400 000 triangles) it opens the window at 1400 x 900 in the 1+3 layout,
// waits for the full-quality frame, times one uninterrupted full render of the 3D view for
// scale, then drags the 3D view (an orbit: a left drag, 60 moves a second) and the window level
// slider of the Volume dock (60 values a second), each for a few seconds. It reports the frames
// shown per second during the drag, the p50 and p95 delay from an input to the first frame
// showing it, the longest time the GUI thread did not turn its event loop (gaps of a 1 ms
// timer), and the time from the end of the drag to the full-quality frame. Writes
// ui-results.json (one record per case and drag) and prints a Markdown table.
#include <QApplication>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "BenchCommandLine.h"
#include "SkullCase.h"
#include "UiDragRecorder.h"
#include "ui/MainWindow.h"
#include "ui/RenderView.h"
#include "util/Stopwatch.h"

using namespace diaphane;
using bench::UiDragResult;

namespace {

constexpr int kInputIntervalMs = 16;  // 60 inputs a second, as a mouse or a slider sends them
constexpr int kLoadTimeoutMs = 300000;
constexpr int kConvergeTimeoutMs = 120000;

struct Options {
  bool quick = false;
  std::string out = "bench-ui-results";
  std::string sharedData = DIAPHANE_SHARED_DATA_DEFAULT;
  std::vector<std::string> cases{"demo", "philips", "skull"};
  int dragMs = 3000;
};

struct BenchCase {
  std::string name;
  std::string path;
};

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    items.push_back(text.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return items;
}

Options parse(int argc, char** argv) {
  Options options;
  bench::forEachArgument(argc, argv,
                         [&](const std::string& argument, const bench::OptionValue& value) {
                           if (argument == "--quick") {
                             options.quick = true;
                             options.cases = {"demo"};
                             options.dragMs = 2000;
                           } else if (argument == "--out") {
                             options.out = value();
                           } else if (argument == "--shared-data") {
                             options.sharedData = value();
                           } else if (argument == "--cases") {
                             options.cases = splitList(value());
                           } else if (argument == "--drag-ms") {
                             options.dragMs = bench::parseCount(value(), 200, 60000);
                           } else {
                             throw bench::UsageError("unknown option " + argument);
                           }
                         });
  return options;
}

BenchCase resolveCase(const std::string& name, const Options& options) {
  const std::string series = options.sharedData + "/philips-head-phantom-ct/series";
  if (name == "demo") return {name, DIAPHANE_DEMO_CASE_DEFAULT};
  if (name == "philips") return {name, series};
  if (name == "skull") {
    std::fprintf(stderr, "building the skull case (once; about a minute)...\n");
    return {name, bench::SkullCase::ensure(series, options.out + "/skull-400k")};
  }
  throw bench::UsageError("unknown case " + name + " (demo, philips, skull)");
}

bool waitFor(const std::function<bool()>& done, int timeoutMs) {
  const Stopwatch waiting;
  while (!done()) {
    if (waiting.elapsedMs() > timeoutMs) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
  }
  return true;
}

// Sends `step(i)` every kInputIntervalMs for `durationMs`, through the event loop.
void runInputs(int durationMs, bench::UiDragRecorder& recorder,
               const std::function<void(int)>& step) {
  const int count = durationMs / kInputIntervalMs;
  int sent = 0;
  QTimer inputs;
  inputs.setTimerType(Qt::PreciseTimer);
  inputs.setInterval(kInputIntervalMs);
  QObject::connect(&inputs, &QTimer::timeout, [&] {
    recorder.input();
    step(sent++);
    if (sent >= count) inputs.stop();
  });
  inputs.start();
  (void)waitFor([&] { return !inputs.isActive(); }, durationMs * 4 + 10000);
}

void sendMouse(QWidget* widget, QEvent::Type type, QPoint at, Qt::MouseButtons buttons) {
  QMouseEvent event(type, QPointF(at), widget->mapToGlobal(QPointF(at)), Qt::LeftButton, buttons,
                    Qt::NoModifier);
  QCoreApplication::sendEvent(widget, &event);
}

UiDragResult orbitDrag(ui::RenderView* view, int durationMs) {
  bench::UiDragRecorder recorder(*view);
  const QPoint centre(view->width() / 2, view->height() / 2);
  recorder.start();
  sendMouse(view, QEvent::MouseButtonPress, centre, Qt::LeftButton);
  // Back and forth across a quarter of the view, so the case stays in sight.
  runInputs(durationMs, recorder, [&](int i) {
    const int phase = i % 120;
    const int offset = phase < 60 ? phase * 4 : (120 - phase) * 4;
    sendMouse(view, QEvent::MouseMove, centre + QPoint(offset, offset / 4), Qt::LeftButton);
  });
  recorder.input();
  sendMouse(view, QEvent::MouseButtonRelease, centre, Qt::NoButton);
  recorder.endDrag();
  (void)recorder.waitForConvergence(kConvergeTimeoutMs);
  return recorder.result();
}

UiDragResult windowDrag(ui::MainWindow& window, ui::RenderView* view, int durationMs) {
  auto* level = window.findChild<QSlider*>(QStringLiteral("windowLevel"));
  if (level == nullptr) throw std::runtime_error("no window level slider");
  bench::UiDragRecorder recorder(*view);
  const int start = level->value();
  recorder.start();
  level->setSliderDown(true);
  runInputs(durationMs, recorder, [&](int i) {
    const int phase = i % 80;
    level->setValue(start + (phase < 40 ? phase : 80 - phase) * 5);
  });
  recorder.input();
  level->setValue(start);
  level->setSliderDown(false);
  recorder.endDrag();
  (void)recorder.waitForConvergence(kConvergeTimeoutMs);
  return recorder.result();
}

// One uninterrupted full-quality render of the 3D view (the median of three), for scale.
double fullFrameMs(ui::RenderView* view) {
  const QSize size = view->size() * view->devicePixelRatioF();
  const render::RendererSettings kept = view->rendererSettings();
  render::RendererSettings everyPass = kept;
  everyPass.reuseUnchangedFrames = false;
  everyPass.reuseUnchangedLists = false;
  view->setRendererSettings(everyPass);
  std::vector<double> times;
  for (int i = 0; i < 3; ++i) {
    const Stopwatch frame;
    (void)view->renderImage(size);
    times.push_back(frame.elapsedMs());
  }
  view->setRendererSettings(kept);
  std::sort(times.begin(), times.end());
  return times[1];
}

std::vector<UiDragResult> runCase(const BenchCase& benchCase, const Options& options,
                                  std::string& glDescription) {
  ui::MainWindow window;
  window.resize(1400, 900);
  window.show();
  QSignalSpy loaded(&window, &ui::MainWindow::loadFinished);
  window.openPaths({QString::fromStdString(benchCase.path)}, true);
  if (!loaded.wait(kLoadTimeoutMs) || !loaded.first().first().toBool()) {
    throw std::runtime_error("cannot open " + benchCase.path);
  }
  auto* view = window.findChild<ui::RenderView*>(QStringLiteral("renderView"));
  if (!waitFor([view] { return view->isConverged(); }, kConvergeTimeoutMs)) {
    throw std::runtime_error("the 3D view did not converge on " + benchCase.name);
  }
  glDescription = view->openGlDescription().toStdString();
  const double full = fullFrameMs(view);
  (void)waitFor([view] { return view->isConverged(); }, kConvergeTimeoutMs);
  std::vector<UiDragResult> results{orbitDrag(view, options.dragMs),
                                    windowDrag(window, view, options.dragMs)};
  results[0].drag = "orbit";
  results[1].drag = "window";
  for (UiDragResult& result : results) {
    result.caseName = benchCase.name;
    result.fullFrameMs = full;
  }
  return results;
}

void write(const std::vector<UiDragResult>& results, const Options& options,
           const std::string& gl) {
  nlohmann::json records = nlohmann::json::array();
  for (const UiDragResult& r : results) {
    records.push_back({{"case", r.caseName},
                       {"drag", r.drag},
                       {"fpsDuringDrag", r.fpsDuringDrag},
                       {"p50InputDelayMs", r.p50InputDelayMs},
                       {"p95InputDelayMs", r.p95InputDelayMs},
                       {"longestStallMs", r.longestStallMs},
                       {"convergedMs", r.convergedMs},
                       {"fullFrameMs", r.fullFrameMs},
                       {"dragMs", r.dragMs},
                       {"inputs", r.inputs},
                       {"framesDuringDrag", r.framesDuringDrag}});
  }
  std::filesystem::create_directories(options.out);
  std::ofstream(options.out + "/ui-results.json") << records.dump(2) << "\n";
  std::printf(
      "# diaphane-bench-ui\n\n- GL: %s\n- CPU: %s\n- window 1400 x 900, 1+3 layout; %d ms drags, "
      "an input every %d ms\n\n",
      gl.c_str(), bench::cpuDescription().c_str(), options.dragMs, kInputIntervalMs);
  std::printf(
      "| case | drag | frames/s during drag | p50 / p95 input delay ms | longest stall ms | "
      "converged ms | one full frame ms |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const UiDragResult& r : results) {
    std::printf("| %s | %s | %.1f | %.0f / %.0f | %.0f | %.0f | %.0f |\n", r.caseName.c_str(),
                r.drag.c_str(), r.fpsDuringDrag, r.p50InputDelayMs, r.p95InputDelayMs,
                r.longestStallMs, r.convergedMs, r.fullFrameMs);
  }
}

}  // namespace

int main(int argc, char** argv) {
  QApplication application(argc, argv);
  // The window's settings and recent files are the benchmark's own, not the user's.
  QStandardPaths::setTestModeEnabled(true);
  return bench::guardedMain("diaphane-bench-ui", [&] {
    const Options options = parse(argc, argv);
    std::vector<UiDragResult> results;
    std::string glDescription;
    for (const std::string& name : options.cases) {
      const BenchCase benchCase = resolveCase(name, options);
      for (UiDragResult& result : runCase(benchCase, options, glDescription)) {
        results.push_back(result);
      }
    }
    write(results, options, glDescription);
    return 0;
  });
}
