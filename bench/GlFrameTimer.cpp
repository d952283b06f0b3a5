#include "GlFrameTimer.h"

#include <QOpenGLVersionFunctionsFactory>
#include <algorithm>
#include <stdexcept>

#include "reference/ImageDifference.h"
#include "render/OffscreenFramebuffer.h"

namespace diaphane::bench {

struct GlFrameTimer::Track {
  std::unique_ptr<render::OffscreenFramebuffer> target;
  std::vector<double> wall, depth, list, resolve, total;
  std::vector<std::uint8_t> firstImage;
  TimedRun run;

  void record(double elapsed, const render::FrameStatistics& statistics) {
    wall.push_back(elapsed);
    depth.push_back(statistics.depthPassMs);
    list.push_back(statistics.listPassMs);
    resolve.push_back(statistics.resolvePassMs);
    total.push_back(statistics.totalGpuMs);
    run.maxAttempts = std::max(run.maxAttempts, statistics.attempts);
    run.last = statistics;
  }
};

GlFrameTimer::GlFrameTimer(const Case& shownCase) : case_(shownCase) {
  if (!context_.isValid()) throw std::runtime_error(context_.error());
  gl_ = QOpenGLVersionFunctionsFactory::get<QOpenGLFunctions_4_5_Core>(context_.context());
  if (gl_ == nullptr) throw std::runtime_error("no OpenGL 4.5 core functions");
  (void)renderer(0);
}

GlFrameTimer::~GlFrameTimer() {
  if (context_.isValid()) (void)context_.makeCurrent();
  renderers_.clear();
}

double GlFrameTimer::defaultStepMm() {
  render::HybridRenderer& first = renderer(0);
  const render::RendererSettings kept = first.settings();
  first.setSettings({});
  const double step = first.stepMm();
  first.setSettings(kept);
  return step;
}

glm::dmat4 GlFrameTimer::projection(const Camera& camera, glm::ivec2 size) const {
  return camera.projection(static_cast<double>(size.x) / size.y, case_.sceneBounds());
}

std::vector<TimedRun> GlFrameTimer::time(const std::vector<Configuration>& configurations,
                                         glm::ivec2 size, const std::vector<Camera>& path,
                                         int warmup, int frames) {
  return time(configurations, {}, size, path, warmup, frames).ours;
}

InterleavedRun GlFrameTimer::time(const std::vector<Configuration>& configurations,
                                  const std::vector<InterleavedPeer*>& peers, glm::ivec2 size,
                                  const std::vector<Camera>& path, int warmup, int frames) {
  makeCurrent();
  std::vector<Track> tracks(configurations.size());
  for (Track& track : tracks)
    track.target = std::make_unique<render::OffscreenFramebuffer>(*gl_, size);
  std::vector<std::vector<double>> peerTimes(peers.size());
  for (int frame = 0; frame < warmup + frames; ++frame) {
    const Camera& camera = path[static_cast<std::size_t>(frame) % path.size()];
    const bool firstCamera = static_cast<std::size_t>(frame) % path.size() == 0;
    const bool timed = frame >= warmup;
    for (std::size_t i = 0; i < configurations.size(); ++i)
      renderTimed(configurations[i], tracks[i], camera, size, timed, firstCamera);
    for (std::size_t i = 0; i < peers.size(); ++i) {
      const double elapsed = peers[i]->timedFrame(camera);
      if (timed) peerTimes[i].push_back(elapsed);
    }
  }
  InterleavedRun result;
  result.ours = finish(configurations, tracks, path.front(), size);
  for (std::vector<double>& times : peerTimes)
    result.peers.push_back(TimingSummary::of(std::move(times)));
  return result;
}

// Every frame, since a peer's frame leaves the peer's context current (VTK makes its own current
// and does not restore ours), and Qt cannot know that: makeCurrent() binds the context again
// even where Qt believes it is current.
void GlFrameTimer::makeCurrent() {
  if (!context_.makeCurrent())
    throw std::runtime_error("cannot make the benchmark's GL context current");
}

// One frame; the span is glFinish, render(), glFinish in our context, the switch to it before.
void GlFrameTimer::renderTimed(const Configuration& configuration, Track& track,
                               const Camera& camera, glm::ivec2 size, bool timed,
                               bool firstCamera) {
  makeCurrent();
  render::HybridRenderer& chosen = renderer(configuration.renderer);
  chosen.setSettings(configuration.settings);
  gl_->glFinish();
  const Clock::time_point start = Clock::now();
  chosen.render(configuration.state, camera.view(), projection(camera, size), track.target->id(),
                size);
  gl_->glFinish();
  const double elapsed = millisecondsSince(start);
  track.run.glErrors += chosen.statistics().glErrors;
  if (!timed) return;
  track.record(elapsed, chosen.statistics());
  // Read outside the timed span: the first camera's first timed frame, for the determinism check.
  if (firstCamera && track.firstImage.empty()) track.firstImage = track.target->readRgba8TopDown();
}

// The image the error is measured on: the first camera, after the timed frames (whatever the
// path's length and the frame count); then the summaries.
std::vector<TimedRun> GlFrameTimer::finish(const std::vector<Configuration>& configurations,
                                           std::vector<Track>& tracks, const Camera& first,
                                           glm::ivec2 size) {
  makeCurrent();
  for (std::size_t i = 0; i < configurations.size(); ++i) {
    render::HybridRenderer& chosen = renderer(configurations[i].renderer);
    chosen.setSettings(configurations[i].settings);
    chosen.render(configurations[i].state, first.view(), projection(first, size),
                  tracks[i].target->id(), size);
    tracks[i].run.image = tracks[i].target->readRgba8TopDown();
  }
  std::vector<TimedRun> runs;
  for (Track& track : tracks) {
    TimedRun& run = track.run;
    run.wall = TimingSummary::of(track.wall);
    run.depth = TimingSummary::of(track.depth);
    run.list = TimingSummary::of(track.list);
    run.resolve = TimingSummary::of(track.resolve);
    run.gpuTotal = TimingSummary::of(track.total);
    if (!track.firstImage.empty()) {
      run.frameToFrameMaxAbs =
          reference::ImageDifference::between(track.firstImage, run.image).maxAbs;
    }
    runs.push_back(std::move(run));
  }
  return runs;
}

render::HybridRenderer& GlFrameTimer::renderer(std::size_t index) {
  while (renderers_.size() <= index) {
    auto added = std::make_unique<render::HybridRenderer>();
    if (!added->setCase(case_)) throw std::runtime_error(added->sceneError());
    renderers_.push_back(std::move(added));
  }
  return *renderers_[index];
}

}  // namespace diaphane::bench
