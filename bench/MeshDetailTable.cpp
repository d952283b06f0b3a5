#include "MeshDetailTable.h"

#include <cstdio>
#include <vector>

#include "GlFrameTimer.h"
#include "model/Camera.h"
#include "model/Case.h"
#include "reference/ImageDifference.h"

namespace diaphane::bench {
namespace {

constexpr double kDetailPixels[] = {0.0, 0.25, 0.5, 1.0, 2.0};

struct Scene {
  const char* name;
  RenderMode mode;
  float opacity;  // every segment's; < 0: the case's own
};

constexpr Scene kScenes[] = {{"meshes", RenderMode::MeshesOnly, -1.0F},
                             {"hybrid, translucent (0.4)", RenderMode::Hybrid, 0.4F}};

std::size_t levelCount(const Case& shownCase) {
  std::size_t levels = 0;
  for (const Segment& segment : shownCase.segments) levels += segment.levels.size();
  return levels;
}

void printRow(const Scene& scene, glm::ivec2 size, double detail, const TimedRun& run,
              const TimedRun& full) {
  const reference::ImageDifference difference =
      reference::ImageDifference::between(run.image, full.image);
  std::printf("| %s | %d x %d | %.2g | %llu | %zu | %.1f | %.1f | %.2f | %.3f | %d |\n", scene.name,
              size.x, size.y, detail, static_cast<unsigned long long>(run.last.trianglesDrawn),
              run.last.segmentsCoarser, run.list.median, run.wall.median,
              full.wall.median / run.wall.median, difference.rmse, difference.maxAbs);
}

}  // namespace

void MeshDetailTable::run(GlFrameTimer& timer, const Case& shownCase, double levelsBuiltMs) const {
  const Camera camera = *Camera::named("anterior", shownCase.sceneBounds());
  std::printf("\n## Mesh level of detail, %d warm-up + %d timed frames\n\n", warmup_, frames_);
  std::printf(
      "%zu coarser levels over %zu segments, built in %.0f ms at load. Detail: "
      "RendererSettings::meshDetailPixels, the most a level's surface may lie from the full "
      "mesh's, in pixels at the segment's nearest distance (0: the full meshes). Times: median "
      "ms, every row of a size rendered in turn. Difference: the 8-bit image against the "
      "full-mesh frame of the same scene and size, RMSE and max in LSB.\n\n",
      levelCount(shownCase), shownCase.segments.size(), levelsBuiltMs);
  std::printf(
      "| scene | size | detail px | triangles drawn | segments coarser | list pass | wall | "
      "speed-up | RMSE | max |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (const glm::ivec2 size : {size_, size_ / 2}) {
    std::vector<Configuration> configurations;
    for (const Scene& scene : kScenes) {
      for (const double detail : kDetailPixels) {
        Configuration configuration;
        configuration.renderer = configurations.size();
        configuration.state = shownCase.visualState;
        configuration.state.renderMode = scene.mode;
        if (scene.opacity >= 0.0F) {
          for (SegmentAppearance& look : configuration.state.segments) look.opacity = scene.opacity;
        }
        configuration.settings.reuseUnchangedFrames = false;
        configuration.settings.reuseUnchangedLists = false;
        configuration.settings.meshDetailPixels = detail;
        configurations.push_back(std::move(configuration));
      }
    }
    const std::vector<TimedRun> runs = timer.time(configurations, size, {camera}, warmup_, frames_);
    const std::size_t perScene = std::size(kDetailPixels);
    for (std::size_t i = 0; i < runs.size(); ++i) {
      printRow(kScenes[i / perScene], size, kDetailPixels[i % perScene], runs[i],
               runs[i - i % perScene]);
    }
  }
}

}  // namespace diaphane::bench
