#include "UiDragRecorder.h"

#include <QCoreApplication>
#include <QEventLoop>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "ui/RenderView.h"
#include "util/Stopwatch.h"

namespace diaphane::bench {
namespace {

double percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double position = fraction * static_cast<double>(values.size() - 1);
  const auto lower = static_cast<std::size_t>(std::floor(position));
  const std::size_t upper = std::min(lower + 1, values.size() - 1);
  return values[lower] + (values[upper] - values[lower]) * (position - static_cast<double>(lower));
}

}  // namespace

UiDragRecorder::UiDragRecorder(ui::RenderView& view) : view_(view) {
  ticker_.setTimerType(Qt::PreciseTimer);
  ticker_.setInterval(1);
  connect(&ticker_, &QTimer::timeout, this, &UiDragRecorder::tick);
  connect(&view_, &ui::RenderView::frameShown, this,
          [this](double inputsAtMs, bool) { frameShown(inputsAtMs); });
  connect(&view_, &ui::RenderView::frameConverged, this, [this] {
    if (dragEndMs_ > 0.0 && convergedAtMs_ == 0.0) convergedAtMs_ = Stopwatch::nowMs();
  });
}

void UiDragRecorder::start() {
  startMs_ = Stopwatch::nowMs();
  lastTickMs_ = startMs_;
  ticker_.start();
}

void UiDragRecorder::tick() {
  const double now = Stopwatch::nowMs();
  longestStallMs_ = std::max(longestStallMs_, now - lastTickMs_);
  lastTickMs_ = now;
}

void UiDragRecorder::input() { inputsAtMs_.push_back(Stopwatch::nowMs()); }

void UiDragRecorder::endDrag() { dragEndMs_ = Stopwatch::nowMs(); }

void UiDragRecorder::frameShown(double inputsAtMs) {
  frames_.push_back({inputsAtMs, Stopwatch::nowMs()});
  if (std::getenv("DIAPHANE_BENCH_VERBOSE") != nullptr) {
    const FrameQuality quality = view_.shownQuality();
    const render::FrameStatistics& statistics = view_.statistics();
    std::fprintf(stderr,
                 "frame at %.0f ms: scale %.3f step x%.0f, %dx%d, mesh %.0f ms, resolve %.0f ms, "
                 "inputs %.0f ms old\n",
                 frames_.back().shownAtMs - startMs_, quality.resolutionScale, quality.stepFactor,
                 view_.lastFrameSize().x, view_.lastFrameSize().y, statistics.meshWallMs,
                 statistics.resolveWallMs, frames_.back().shownAtMs - inputsAtMs);
  }
}

bool UiDragRecorder::waitForConvergence(int timeoutMs) {
  const Stopwatch waiting;
  while (convergedAtMs_ == 0.0 && waiting.elapsedMs() < timeoutMs) {
    if (view_.isConverged() && !frames_.empty() && frames_.back().shownAtMs >= dragEndMs_) {
      convergedAtMs_ = frames_.back().shownAtMs;
      break;
    }
    QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
  }
  ticker_.stop();
  return convergedAtMs_ > 0.0;
}

UiDragResult UiDragRecorder::result() const {
  UiDragResult result;
  result.dragMs = dragEndMs_ - startMs_;
  result.inputs = static_cast<int>(inputsAtMs_.size());
  result.framesDuringDrag =
      static_cast<int>(std::count_if(frames_.begin(), frames_.end(), [this](const Shown& frame) {
        return frame.shownAtMs >= startMs_ && frame.shownAtMs <= dragEndMs_;
      }));
  result.fpsDuringDrag =
      result.dragMs > 0.0 ? 1000.0 * result.framesDuringDrag / result.dragMs : 0.0;
  // Each input is shown by the first frame whose inputs were taken after it.
  std::vector<double> delays;
  for (const double input : inputsAtMs_) {
    const auto shown = std::find_if(frames_.begin(), frames_.end(), [input](const Shown& frame) {
      return frame.inputsAtMs >= input;
    });
    if (shown != frames_.end()) delays.push_back(shown->shownAtMs - input);
  }
  result.p50InputDelayMs = percentile(delays, 0.5);
  result.p95InputDelayMs = percentile(delays, 0.95);
  result.longestStallMs = longestStallMs_;
  result.convergedMs = convergedAtMs_ > 0.0 ? convergedAtMs_ - dragEndMs_ : -1.0;
  return result;
}

}  // namespace diaphane::bench
