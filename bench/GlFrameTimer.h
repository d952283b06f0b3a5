#pragma once
// Times configurations of the hybrid renderer on one case in an offscreen GL 4.5 context. The
// configurations are rendered interleaved, frame by frame in turn, so that their ratios share
// whatever else the machine is doing; each configuration names its own renderer (programs, node
// buffer, classification table), so switching between them costs nothing. Each frame follows a
// camera path (one camera, or a short orbit). Peers in GL contexts of their own (VTK) can join
// the rounds (InterleavedPeer): each round then renders one frame of every configuration, then
// one of every peer, with the same camera.
#include <QOpenGLFunctions_4_5_Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "InterleavedPeer.h"
#include "TimingSummary.h"
#include "model/Camera.h"
#include "model/Case.h"
#include "render/FrameStatistics.h"
#include "render/GlLimits.h"
#include "render/HybridRenderer.h"
#include "render/OffscreenGlContext.h"
#include "render/RendererSettings.h"

namespace diaphane::bench {

// One measured configuration.
struct TimedRun {
  TimingSummary wall;  // glFinish, render(), glFinish
  TimingSummary depth;
  TimingSummary list;
  TimingSummary resolve;
  TimingSummary gpuTotal;        // the GL timestamps of FrameStatistics
  render::FrameStatistics last;  // of the last timed frame
  int maxAttempts = 0;
  unsigned glErrors = 0;
  std::vector<std::uint8_t> image;  // the first camera's frame, RGBA8 top-down, after timing
  int frameToFrameMaxAbs = 0;       // the first camera's first timed frame against `image`
};

struct Configuration {
  std::size_t renderer = 0;
  VisualState state;
  render::RendererSettings settings;
};

// What one call of GlFrameTimer::time with peers measured, each in the order it was given.
struct InterleavedRun {
  std::vector<TimedRun> ours;
  std::vector<TimingSummary> peers;  // wall ms per frame, as each peer reported it
};

class GlFrameTimer {
 public:
  explicit GlFrameTimer(const Case& shownCase);
  ~GlFrameTimer();
  GlFrameTimer(const GlFrameTimer&) = delete;
  GlFrameTimer& operator=(const GlFrameTimer&) = delete;

  [[nodiscard]] render::GlLimits limits() const { return context_.limits(); }
  // The step of the default settings (half the smallest voxel spacing).
  [[nodiscard]] double defaultStepMm();
  [[nodiscard]] glm::dmat4 projection(const Camera& camera, glm::ivec2 size) const;
  // The context's functions, the context made current (for measurements of its own).
  [[nodiscard]] QOpenGLFunctions_4_5_Core& functions() {
    makeCurrent();
    return *gl_;
  }

  // `warmup` untimed rounds, then `frames` timed ones; frame f uses path[f % path.size()].
  std::vector<TimedRun> time(const std::vector<Configuration>& configurations, glm::ivec2 size,
                             const std::vector<Camera>& path, int warmup, int frames);
  // The same with `peers` in every round, after the configurations.
  InterleavedRun time(const std::vector<Configuration>& configurations,
                      const std::vector<InterleavedPeer*>& peers, glm::ivec2 size,
                      const std::vector<Camera>& path, int warmup, int frames);

 private:
  struct Track;

  render::HybridRenderer& renderer(std::size_t index);
  void makeCurrent();
  void renderTimed(const Configuration& configuration, Track& track, const Camera& camera,
                   glm::ivec2 size, bool timed, bool firstCamera);
  std::vector<TimedRun> finish(const std::vector<Configuration>& configurations,
                               std::vector<Track>& tracks, const Camera& first, glm::ivec2 size);

  const Case& case_;
  render::OffscreenGlContext context_;
  QOpenGLFunctions_4_5_Core* gl_ = nullptr;
  std::vector<std::unique_ptr<render::HybridRenderer>> renderers_;
};

}  // namespace diaphane::bench
