#include "GlFrameTimer.h"

#include <QOpenGLVersionFunctionsFactory>
#include <algorithm>
#include <stdexcept>

#include "reference/ImageDifference.h"
#include "render/OffscreenFramebuffer.h"

namespace diaphane::bench {
namespace {

struct Track {
  std::unique_ptr<render::OffscreenFramebuffer> target;
  std::vector<double> wall, depth, list, resolve, total;
  std::vector<std::uint8_t> firstImage;
  TimedRun run;
};

void record(Track& track, double elapsed, const render::FrameStatistics& statistics) {
  track.wall.push_back(elapsed);
  track.depth.push_back(statistics.depthPassMs);
  track.list.push_back(statistics.listPassMs);
  track.resolve.push_back(statistics.resolvePassMs);
  track.total.push_back(statistics.totalGpuMs);
  track.run.maxAttempts = std::max(track.run.maxAttempts, statistics.attempts);
  track.run.last = statistics;
}

}  // namespace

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
  // Another GL user in the process (VTK's window) may have made its own context current.
  if (!context_.makeCurrent())
    throw std::runtime_error("cannot make the benchmark's GL context current");
  std::vector<Track> tracks(configurations.size());
  for (Track& track : tracks)
    track.target = std::make_unique<render::OffscreenFramebuffer>(*gl_, size);
  for (int frame = 0; frame < warmup + frames; ++frame) {
    const Camera& camera = path[static_cast<std::size_t>(frame) % path.size()];
    const bool firstCamera = static_cast<std::size_t>(frame) % path.size() == 0;
    for (std::size_t i = 0; i < configurations.size(); ++i) {
      render::HybridRenderer& chosen = renderer(configurations[i].renderer);
      chosen.setSettings(configurations[i].settings);
      gl_->glFinish();
      const Clock::time_point start = Clock::now();
      chosen.render(configurations[i].state, camera.view(), projection(camera, size),
                    tracks[i].target->id(), size);
      gl_->glFinish();
      const double elapsed = millisecondsSince(start);
      tracks[i].run.glErrors += chosen.statistics().glErrors;
      if (frame < warmup) continue;
      record(tracks[i], elapsed, chosen.statistics());
      // Read outside the timed span: the first camera's first timed frame, for the determinism
      // check.
      if (firstCamera && tracks[i].firstImage.empty())
        tracks[i].firstImage = tracks[i].target->readRgba8TopDown();
    }
  }
  // The image the error is measured on: the first camera, after the timed frames (whatever the
  // path's length and the frame count).
  for (std::size_t i = 0; i < configurations.size(); ++i) {
    render::HybridRenderer& chosen = renderer(configurations[i].renderer);
    chosen.setSettings(configurations[i].settings);
    chosen.render(configurations[i].state, path.front().view(), projection(path.front(), size),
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
