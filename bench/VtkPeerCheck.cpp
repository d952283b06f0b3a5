// Checks that the VTK peer of the benchmarks (VtkPeerRenderer) shows the same scene as ours: the
// demo case from the anterior camera, rendered by the CPU fine reference (ReferenceRenderer,
// 1/8 voxel, no jitter) and by VTK's GPU ray caster with dual depth peeling at 4 peels (VTK's
// default) and 20 (the paper's), at a step of half the smallest voxel spacing, in the hybrid,
// meshes-only and volume-only modes (the last two show where the differences come from).
// Per method: the median wall time of N frames after W warm-up ones (the two peers interleaved,
// frame by frame), and the ImageDifference against the reference, in LSB.
// Usage: diaphane-bench-vtk-check [--case PATH] [--size WxH] [--frames N] [--warmup N]
//                                 [--images DIR]
// Needs X for VTK's GLX context: QT_QPA_PLATFORM=xcb xvfb-run -a
// build/bench/diaphane-bench-vtk-check
#include <QDir>
#include <QImage>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "BenchCommandLine.h"
#include "VtkPeerRenderer.h"
#include "io/CaseLoader.h"
#include "model/Camera.h"
#include "model/Diagnostic.h"
#include "model/Diagnostics.h"
#include "model/LoadError.h"
#include "reference/ImageDifference.h"
#include "reference/ReferenceRenderer.h"

using namespace diaphane;

namespace {

using Clock = std::chrono::steady_clock;

constexpr int kPeels[] = {4, 20};

struct Options {
  std::string casePath = DIAPHANE_DEMO_CASE_DEFAULT;
  glm::ivec2 size{320, 180};
  int frames = 5;
  int warmup = 2;
  std::string imageFolder;
};

Options parseOptions(int argc, char** argv) {
  Options options;
  bench::forEachArgument(argc, argv,
                         [&](const std::string& argument, const bench::OptionValue& value) {
                           if (argument == "--case") {
                             options.casePath = value();
                           } else if (argument == "--size") {
                             options.size = bench::parseSize(value());
                           } else if (argument == "--frames") {
                             options.frames = bench::parseCount(value(), 1);
                           } else if (argument == "--warmup") {
                             options.warmup = bench::parseCount(value(), 0);
                           } else if (argument == "--images") {
                             options.imageFolder = value();
                           } else {
                             throw bench::UsageError("unknown option " + argument);
                           }
                         });
  return options;
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t middle = values.size() / 2;
  return values.size() % 2 == 1 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
}

void keepImage(const Options& options, const std::string& name, glm::ivec2 size,
               const std::vector<std::uint8_t>& rgba) {
  if (options.imageFolder.empty()) return;
  QDir().mkpath(QString::fromStdString(options.imageFolder));
  const QImage image(rgba.data(), size.x, size.y, size.x * 4, QImage::Format_RGBA8888);
  const QString path = QString::fromStdString(options.imageFolder + "/" + name + ".png");
  if (!image.save(path)) std::fprintf(stderr, "cannot write %s\n", qPrintable(path));
}

// |a - b| x 8 per colour channel, to see where two images differ.
std::vector<std::uint8_t> amplifiedDifference(const std::vector<std::uint8_t>& a,
                                              const std::vector<std::uint8_t>& b) {
  std::vector<std::uint8_t> difference(a.size(), 255);
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    if (i % 4 == 3) continue;
    difference[i] = static_cast<std::uint8_t>(std::min(255, 8 * std::abs(int{a[i]} - int{b[i]})));
  }
  return difference;
}

struct ModeRow {
  const char* name;
  RenderMode mode;
};

void printRow(const char* mode, const std::string& method, double ms,
              const reference::ImageDifference& d) {
  std::printf("| %s | %s | %.1f | %.2f | %d | %d | %.2f %% |\n", mode, method.c_str(), ms, d.rmse,
              d.maxAbs, d.percentile999, 100.0 * d.fractionOver1);
}

void checkMode(const Options& options, const Case& shownCase, const Camera& camera,
               const ModeRow& row, std::vector<std::unique_ptr<bench::VtkPeerRenderer>>& peers) {
  VisualState state = shownCase.visualState;
  state.renderMode = row.mode;
  const glm::ivec2 size = options.size;
  const double aspect = static_cast<double>(size.x) / size.y;
  const Volume* volume = shownCase.volume.get();

  const reference::ReferenceRenderer reference(shownCase);
  reference::ReferenceSettings fine;
  fine.stepMm = reference::ReferenceRenderer::fineStepMm(volume);
  const Clock::time_point start = Clock::now();
  const std::vector<std::uint8_t> fineImage =
      reference
          .render(state, camera.view(), camera.projection(aspect, shownCase.sceneBounds()), size,
                  fine)
          .toRgba8TopDown();
  const double referenceMs =
      std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  keepImage(options, std::string(row.name) + "-reference", size, fineImage);
  printRow(row.name, "CPU fine reference (1 frame)", referenceMs, reference::ImageDifference{});

  const double step = reference::ReferenceRenderer::defaultStepMm(volume);
  std::vector<std::vector<double>> times(peers.size());
  std::vector<bench::PeerFrame> last(peers.size());
  for (int frame = 0; frame < options.warmup + options.frames; ++frame) {
    for (std::size_t i = 0; i < peers.size(); ++i) {
      last[i] = peers[i]->render(state, camera, size, step);
      if (frame >= options.warmup) times[i].push_back(last[i].wallMs);
    }
  }
  for (std::size_t i = 0; i < peers.size(); ++i) {
    const std::string name = "vtk-" + std::to_string(peers[i]->peels()) + "-peels";
    const auto difference = reference::ImageDifference::between(last[i].rgba8TopDown, fineImage);
    printRow(row.name, "VTK, " + std::to_string(peers[i]->peels()) + " peels", median(times[i]),
             difference);
    keepImage(options, std::string(row.name) + "-" + name, size, last[i].rgba8TopDown);
    keepImage(options, std::string(row.name) + "-difference-" + name, size,
              amplifiedDifference(last[i].rgba8TopDown, fineImage));
  }
}

int run(const Options& options) {
  Diagnostics diagnostics;
  Case shownCase = CaseLoader::open({options.casePath}, diagnostics);
  shownCase.syncAppearances();
  const double aspect = static_cast<double>(options.size.x) / options.size.y;
  const Camera camera = *Camera::named("anterior", shownCase.sceneBounds(), aspect);
  const double step = reference::ReferenceRenderer::defaultStepMm(shownCase.volume.get());

  std::printf("# diaphane-bench-vtk-check\n\n");
  std::printf("- case: %s (%s), %zu segments; camera: anterior; %d x %d\n", shownCase.name.c_str(),
              options.casePath.c_str(), shownCase.segments.size(), options.size.x, options.size.y);
  std::printf(
      "- VTK: vtkGPUVolumeRayCastMapper, dual depth peeling with volumes, step %.4g mm "
      "(half the smallest spacing), jitter on; median wall ms of %d frames after %d "
      "warm-up (glFinish, Render(), glFinish; the read-back outside), the peers interleaved\n",
      step, options.frames, options.warmup);
  std::printf(
      "- error against the CPU fine reference (1/8 of the smallest spacing, no jitter), "
      "in LSB: RMSE, max, p99.9, share of channel values over 1 LSB\n\n");
  std::printf("| mode | method | ms | RMSE | max | p99.9 | > 1 LSB |\n");
  std::printf("|---|---|---|---|---|---|---|\n");

  std::vector<std::unique_ptr<bench::VtkPeerRenderer>> peers;
  for (const int peels : kPeels) {
    peers.push_back(std::make_unique<bench::VtkPeerRenderer>(shownCase, peels));
  }
  const ModeRow rows[] = {{"hybrid", RenderMode::Hybrid},
                          {"meshes", RenderMode::MeshesOnly},
                          {"volume", RenderMode::VolumeOnly}};
  for (const ModeRow& row : rows) {
    checkMode(options, shownCase, camera, row, peers);
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return diaphane::bench::guardedMain("diaphane-bench-vtk-check",
                                      [&] { return run(parseOptions(argc, argv)); });
}
