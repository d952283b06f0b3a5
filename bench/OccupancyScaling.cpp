#include "OccupancyScaling.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "GlFrameTimer.h"
#include "model/Camera.h"
#include "model/Case.h"

namespace diaphane::bench {
namespace {

constexpr int kSide = 256;
constexpr double kHuPerMm = 10.0;
// Radii of the visible ball (mm): about 0.5 %, 4 %, 14 %, 33 % of the box, and the ball that
// touches the faces (52 %); the last row shows everything.
constexpr double kRadiiMm[] = {20.0, 40.0, 60.0, 80.0, 128.0, 400.0};

std::shared_ptr<Volume> radialVolume() {
  std::vector<std::int16_t> voxels(static_cast<std::size_t>(kSide) * kSide * kSide);
  const double centre = 0.5 * (kSide - 1);
  std::size_t index = 0;
  for (int k = 0; k < kSide; ++k) {
    for (int j = 0; j < kSide; ++j) {
      for (int i = 0; i < kSide; ++i, ++index) {
        const double distance = glm::length(glm::dvec3(i, j, k) - centre);
        voxels[index] = static_cast<std::int16_t>(std::lround(kHuPerMm * distance));
      }
    }
  }
  glm::dmat4 indexToPatient(1.0);
  indexToPatient[3] = glm::dvec4(-centre, -centre, -centre, 1.0);
  return std::make_shared<Volume>(glm::ivec3(kSide), indexToPatient, std::move(voxels));
}

// Faint (so no ray stops early) and visible below `radiusMm` * 10 HU.
VisualState ballState(double radiusMm) {
  VisualState state;
  state.renderMode = RenderMode::VolumeOnly;
  state.windowing = {0.0, 2.0 * kHuPerMm * 450.0};
  state.transferFunction.enabled = true;
  state.transferFunction.unitDistanceMm = 1.0;
  const double edge = kHuPerMm * radiusMm;
  state.transferFunction.points = {{0.0, {1.0F, 0.9F, 0.7F, 0.004F}},
                                   {edge, {0.8F, 0.5F, 0.3F, 0.004F}},
                                   {edge + 1.0, {0.8F, 0.5F, 0.3F, 0.0F}}};
  return state;
}

double occupiedFraction(const Volume& volume, double radiusMm) {
  std::size_t visible = 0;
  for (const std::int16_t value : volume.voxels())
    visible += value <= kHuPerMm * radiusMm ? 1U : 0U;
  return static_cast<double>(visible) / static_cast<double>(volume.voxelCount());
}

}  // namespace

void OccupancyScaling::run() const {
  Case scene;
  scene.name = "radial ball";
  scene.volume = radialVolume();
  GlFrameTimer timer(scene);
  std::vector<Configuration> configurations;
  for (const double radius : kRadiiMm) {
    for (const bool skip : {true, false}) {
      Configuration configuration;
      configuration.renderer = configurations.size();
      configuration.state = ballState(radius);
      configuration.settings.reuseUnchangedFrames = false;
      configuration.settings.skipEmptyBricks = skip;
      configurations.push_back(configuration);
    }
  }
  const Camera camera =
      *Camera::named("anterior", scene.sceneBounds(), static_cast<double>(size_.x) / size_.y);
  const std::vector<TimedRun> runs = timer.time(configurations, size_, {camera}, warmup_, frames_);
  std::printf("\n## Frame time against the occupied part of the volume, %d x %d\n\n", size_.x,
              size_.y);
  std::printf(
      "Volume only, a %d^3 volume at 1 mm (%d^3 mm box), HU = %g x the distance from its centre, "
      "a faint transfer function visible below the radius x %g HU; default step %.3g mm; %d "
      "warm-up + %d "
      "timed frames, all rows interleaved. Median [min-max] wall ms.\n\n",
      kSide, kSide, kHuPerMm, kHuPerMm, timer.defaultStepMm(), warmup_, frames_);
  std::printf(
      "| visible ball radius mm | occupied voxels | bricks sampled | skipping | every brick | "
      "skipping / every |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (std::size_t i = 0; i + 1 < runs.size(); i += 2) {
    const double radius = kRadiiMm[i / 2];
    const TimingSummary& skipping = runs[i].wall;
    const TimingSummary& every = runs[i + 1].wall;
    std::printf("| %g | %.1f %% | %.1f %% | %.1f [%.1f-%.1f] | %.1f [%.1f-%.1f] | %.2f |\n", radius,
                100.0 * occupiedFraction(*scene.volume, radius),
                100.0 * runs[i].last.sampledBrickFraction, skipping.median, skipping.min,
                skipping.max, every.median, every.min, every.max, skipping.median / every.median);
  }
  const bool identical = [&] {
    for (std::size_t i = 0; i + 1 < runs.size(); i += 2) {
      if (runs[i].image != runs[i + 1].image) return false;
    }
    return true;
  }();
  std::printf("\nImages with and without skipping: %s.\n",
              identical ? "bit-identical in every row" : "DIFFERENT");
}

}  // namespace diaphane::bench
