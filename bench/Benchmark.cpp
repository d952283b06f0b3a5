// diaphane-bench: run time against error, side by side with the peers, in one run.
//
// For each scene (SceneLibrary), size and step (a number of samples across the scene box's
// diagonal), each method renders the same frames over a short orbit of the scene's camera:
// - diaphane: the hybrid renderer (corrected resolve), jitter on;
// - paper: the paper's Algorithm 2 as written (RendererSettings::paperVariant);
// - preintegrated: ours with pre-integrated classification (RendererSettings::preintegrated);
// - diaphane-lod: ours with the meshes' levels of detail at half a pixel
//   (RendererSettings::meshDetailPixels, what the window's cheaper frames draw);
// - vtk-ddp-4, vtk-ddp-20: VTK 9.1's GPU ray caster with dual depth peeling, 4 and 20 peels.
// The six are interleaved frame by frame (each round one frame of each, in its own GL
// context), so that a noisy machine slows them alike, and each point is repeated --repeats
// times. Time is the median over the repetitions of each one's median wall time per frame after
// warm-up (and the GL timer's for ours); the speed ratios against VTK are taken repetition by
// repetition and reported as their median and spread. Error is measured on the first camera
// against the fine CPU reference (1/8 voxel, no jitter), on every pixel or a seeded random
// subset (--reference-pixels). Writes results.json, results.csv, results.md and one plot per
// scene (plots/<scene>.png) to --out, and prints the Markdown.
//
// Usage: diaphane-bench [--quick] [--out DIR] [--scenes a,b,...] [--sizes WxH,...]
//                       [--samples N,...] [--frames N] [--warmup N] [--repeats N]
//                       [--reference-pixels N] [--no-vtk] [--case PATH] [--shared-data DIR]
// Needs X for GL: QT_QPA_PLATFORM=xcb xvfb-run -a -s "-screen 0 1920x1080x24"
// build/bench/diaphane-bench
#include <QDateTime>
#include <QDir>
#include <QGuiApplication>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "BenchCommandLine.h"
#include "BenchRecord.h"
#include "BenchScene.h"
#include "ErrorTimePlot.h"
#include "GlFrameTimer.h"
#include "GoalSummary.h"
#include "PeerRatio.h"
#include "ReferenceSample.h"
#include "ResultWriter.h"
#include "SceneLibrary.h"
#include "VtkInterleavedPeer.h"
#include "VtkPeerRenderer.h"
#include "geometry/MeshLevels.h"
#include "model/Diagnostic.h"
#include "model/LoadError.h"
#include "reference/ReferenceRenderer.h"

using namespace diaphane;
using namespace diaphane::bench;

namespace {

struct Options {
  bool quick = false;
  bool vtk = true;
  std::string out = "bench-results";
  std::vector<std::string> scenes;  // empty: the default set of the mode
  std::vector<glm::ivec2> sizes;
  std::vector<int> samples;
  int frames = 0;
  int warmup = 0;
  int repeats = 0;
  std::size_t referencePixels = 0;
  std::string casePath = DIAPHANE_DEMO_CASE_DEFAULT;
  std::string sharedData = DIAPHANE_SHARED_DATA_DEFAULT;
};

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream stream(text);
  for (std::string item; std::getline(stream, item, ',');) {
    if (!item.empty()) items.push_back(item);
  }
  return items;
}

int positive(const std::string& text) { return parseCount(text, 1, 1 << 24); }

// --quick: two scenes, one size, five steps, in a few minutes on a 2-core llvmpipe machine.
void applyDefaults(Options& options) {
  if (options.scenes.empty()) {
    options.scenes = options.quick
                         ? std::vector<std::string>{"demo", "analytic-nested-spheres"}
                         : std::vector<std::string>{
                               "demo",         "philips-nested",          "paper-case-1",
                               "paper-case-2", "analytic-nested-spheres", "analytic-crossing-bars",
                               "analytic-slab"};
  }
  if (options.sizes.empty()) {
    options.sizes = options.quick ? std::vector<glm::ivec2>{{320, 180}}
                                  : std::vector<glm::ivec2>{{320, 180}, {640, 360}, {1280, 720}};
  }
  if (options.samples.empty()) {
    options.samples = options.quick ? std::vector<int>{16, 32, 64, 256, 1024}
                                    : std::vector<int>{16, 32, 64, 128, 256, 512, 1024, 2048};
  }
  if (options.frames == 0) options.frames = options.quick ? 5 : 10;
  if (options.warmup == 0) options.warmup = options.quick ? 2 : 3;
  if (options.repeats == 0) options.repeats = options.quick ? 2 : 3;
  if (options.referencePixels == 0) options.referencePixels = options.quick ? 6000 : 20000;
}

Options parseOptions(int argc, char** argv) {
  Options options;
  forEachArgument(argc, argv, [&](const std::string& argument, const OptionValue& value) {
    if (argument == "--quick")
      options.quick = true;
    else if (argument == "--no-vtk")
      options.vtk = false;
    else if (argument == "--out")
      options.out = value();
    else if (argument == "--scenes")
      options.scenes = splitList(value());
    else if (argument == "--sizes") {
      for (const std::string& size : splitList(value())) {
        options.sizes.push_back(parseSize(size));
      }
    } else if (argument == "--samples") {
      for (const std::string& count : splitList(value()))
        options.samples.push_back(positive(count));
    } else if (argument == "--frames")
      options.frames = positive(value());
    else if (argument == "--warmup")
      options.warmup = positive(value());
    else if (argument == "--repeats")
      options.repeats = positive(value());
    else if (argument == "--reference-pixels")
      options.referencePixels = static_cast<std::size_t>(positive(value()));
    else if (argument == "--case")
      options.casePath = value();
    else if (argument == "--shared-data")
      options.sharedData = value();
    else
      throw UsageError("unknown option " + argument);
  });
  applyDefaults(options);
  return options;
}

std::optional<BenchScene> loadScene(const std::string& name, const Options& options) {
  if (name == "demo") return SceneLibrary::demo(options.casePath);
  if (name == "philips-nested") return SceneLibrary::philipsNested(options.sharedData);
  if (name == "paper-case-1") return SceneLibrary::paperCase(1);
  if (name == "paper-case-2") return SceneLibrary::paperCase(2);
  for (BenchScene& scene : SceneLibrary::analytic()) {
    if (scene.name == name) return std::move(scene);
  }
  throw UsageError("unknown scene " + name);
}

// The first camera, then ±5° and ±10° about the view-up axis through the focal point: the same
// path for every method.
std::vector<Camera> orbitPath(const Camera& start) {
  std::vector<Camera> path;
  for (const double degrees : {0.0, 5.0, 10.0, -5.0, -10.0}) {
    Camera camera = start;
    const glm::dmat4 turn =
        glm::rotate(glm::dmat4(1.0), glm::radians(degrees), glm::normalize(start.viewUp));
    camera.position =
        start.focalPoint + glm::dvec3(turn * glm::dvec4(start.position - start.focalPoint, 0.0));
    path.push_back(camera);
  }
  return path;
}

double diagonalMm(const Case& sceneCase) {
  const Bounds box = sceneCase.sceneBounds();
  return glm::length(box.max - box.min);
}

BenchRecord recordOf(const BenchScene& scene, const std::string& method, glm::ivec2 size,
                     double stepMm, int samples, const reference::ImageDifference& error,
                     std::size_t referencePixels) {
  BenchRecord record;
  record.scene = scene.name;
  record.method = method;
  record.width = size.x;
  record.height = size.y;
  record.stepMm = stepMm;
  record.samples = samples;
  record.rmseLsb = error.rmse;
  record.psnrDb = error.psnr;
  record.maxLsb = error.maxAbs;
  record.p999Lsb = error.percentile999;
  record.over1Percent = 100.0 * error.fractionOver1;
  record.referencePixels = referencePixels;
  return record;
}

// Our methods, in the order of the records and of their renderers.
enum class OurMethod : std::size_t {
  Diaphane = 0,
  Paper = 1,
  Preintegrated = 2,
  WithMeshLevels = 3
};
constexpr std::size_t kOurMethods = 4;
// The mesh detail of the diaphane-lod method, in pixels.
constexpr double kLodPixels = 0.5;

std::string nameOf(OurMethod method) {
  if (method == OurMethod::Paper) return "paper";
  if (method == OurMethod::Preintegrated) return "preintegrated";
  if (method == OurMethod::WithMeshLevels) return "diaphane-lod";
  return "diaphane";
}

// One configuration of ours at a step, on its own renderer, every frame rendered and timed
// with every pass.
Configuration ourConfiguration(const BenchScene& scene, double stepMm, OurMethod method) {
  Configuration configuration;
  configuration.renderer = static_cast<std::size_t>(method);
  configuration.state = scene.sceneCase->visualState;
  configuration.settings.stepMm = stepMm;
  configuration.settings.paperVariant = method == OurMethod::Paper;
  configuration.settings.preintegrated = method == OurMethod::Preintegrated;
  configuration.settings.meshDetailPixels = method == OurMethod::WithMeshLevels ? kLodPixels : 0.0;
  configuration.settings.reuseUnchangedFrames = false;
  configuration.settings.reuseUnchangedLists = false;
  return configuration;
}

// What the points at one size share, and their records: method by method (diaphane, paper,
// preintegrated, diaphane-lod, then each VTK peer), each in the order of --samples, from
// records[first] on.
struct SizeRun {
  GlFrameTimer& timer;
  std::vector<std::unique_ptr<VtkPeerRenderer>>& vtk;
  const BenchScene& scene;
  const Options& options;
  glm::ivec2 size;
  const std::vector<Camera>& path;
  const ReferenceSample& reference;
  std::vector<BenchRecord>& records;
  std::size_t first;

  [[nodiscard]] std::size_t methods() const { return kOurMethods + vtk.size(); }
  [[nodiscard]] BenchRecord& at(std::size_t method, std::size_t step) const {
    return records[first + method * options.samples.size() + step];
  }
};

// The first repetition makes the point's record with its error (the first camera's image
// against the reference); every repetition adds its median time.
void addRepetition(const SizeRun& run, std::size_t method, std::size_t step,
                   const std::string& name, double ms,
                   const std::function<std::vector<std::uint8_t>()>& image) {
  BenchRecord& record = run.at(method, step);
  if (record.repetitionMs.empty()) {
    const int samples = run.options.samples[step];
    record = recordOf(run.scene, name, run.size, diagonalMm(*run.scene.sceneCase) / samples,
                      samples, run.reference.errorOf(image()), run.reference.pixelCount());
  }
  record.repetitionMs.push_back(ms);
}

void addOurs(const SizeRun& run, std::size_t method, std::size_t step, const TimedRun& ours) {
  addRepetition(run, method, step, nameOf(static_cast<OurMethod>(method)), ours.wall.median,
                [&] { return ours.image; });
  BenchRecord& record = run.at(method, step);
  record.repetitionGpuMs.push_back(ours.gpuTotal.median);
  record.nodeBytes = ours.last.nodeBytes;
  record.textureBytes = ours.last.textureBytes;
}

// One repetition of one point: warm-up rounds, then timed rounds, each one frame of diaphane,
// the paper's variant, pre-integration and every VTK peer in turn over the orbit, so that all share
// the machine's noise of the moment.
void measurePoint(const SizeRun& run, std::size_t step) {
  const double stepMm = diagonalMm(*run.scene.sceneCase) / run.options.samples[step];
  std::vector<Configuration> configurations;
  for (std::size_t m = 0; m < kOurMethods; ++m)
    configurations.push_back(ourConfiguration(run.scene, stepMm, static_cast<OurMethod>(m)));
  std::vector<std::unique_ptr<VtkInterleavedPeer>> adapters;
  std::vector<InterleavedPeer*> peers;
  for (const auto& peer : run.vtk) {
    adapters.push_back(std::make_unique<VtkInterleavedPeer>(*peer, run.scene.sceneCase->visualState,
                                                            run.size, stepMm));
    peers.push_back(adapters.back().get());
  }
  const InterleavedRun measured = run.timer.time(configurations, peers, run.size, run.path,
                                                 run.options.warmup, run.options.frames);
  for (std::size_t m = 0; m < configurations.size(); ++m) addOurs(run, m, step, measured.ours[m]);
  for (std::size_t p = 0; p < adapters.size(); ++p) {
    addRepetition(run, configurations.size() + p, step,
                  "vtk-ddp-" + std::to_string(run.vtk[p]->peels()), measured.peers[p].median,
                  [&] { return adapters[p]->frame(run.path.front()).rgba8TopDown; });
  }
}

void summariseRepetitions(BenchRecord& record) {
  record.medianMs = TimingSummary::of(record.repetitionMs).median;
  if (!record.repetitionGpuMs.empty())
    record.gpuMs = TimingSummary::of(record.repetitionGpuMs).median;
}

// --repeats passes over every point at this size: a point's repetitions are spread over the
// size's whole run rather than back to back, so that one burst of noise reaches only one of
// them (each pass warms up again, since the step changes between points).
void measureSize(const SizeRun& run) {
  run.records.resize(run.first + run.methods() * run.options.samples.size());
  for (int repetition = 0; repetition < run.options.repeats; ++repetition) {
    std::fprintf(stderr, "    repetition %d of %d\n", repetition + 1, run.options.repeats);
    for (std::size_t step = 0; step < run.options.samples.size(); ++step) measurePoint(run, step);
  }
  for (std::size_t i = run.first; i < run.records.size(); ++i) summariseRepetitions(run.records[i]);
}

// The VTK peers of a scene, built once (the volume and the meshes are uploaded once), each in
// an offscreen window and GL context of its own.
std::vector<std::unique_ptr<VtkPeerRenderer>> vtkPeers(const BenchScene& scene,
                                                       const Options& options) {
  std::vector<std::unique_ptr<VtkPeerRenderer>> peers;
  if (!options.vtk) return peers;
  for (const int peels : {4, 20})
    peers.push_back(std::make_unique<VtkPeerRenderer>(*scene.sceneCase, peels));
  return peers;
}

// Returns the GL implementation that ran it.
std::string measureScene(const BenchScene& scene, const Options& options,
                         std::vector<BenchRecord>& records) {
  std::fprintf(stderr, "scene %s: %s\n", scene.name.c_str(), scene.description.c_str());
  // The levels serve diaphane-lod only: the other methods draw the full meshes.
  MeshLevels::buildFor(*scene.sceneCase, std::thread::hardware_concurrency());
  GlFrameTimer timer(*scene.sceneCase);
  std::vector<std::unique_ptr<VtkPeerRenderer>> vtk = vtkPeers(scene, options);
  const reference::ReferenceRenderer fine(*scene.sceneCase);  // one BVH for every size
  const std::vector<Camera> path = orbitPath(scene.camera);
  for (const glm::ivec2 size : options.sizes) {
    const ReferenceSample reference(fine, *scene.sceneCase, scene.sceneCase->visualState,
                                    path.front(), size, options.referencePixels);
    std::fprintf(stderr, "  %dx%d: reference on %zu pixels in %.1f s\n", size.x, size.y,
                 reference.pixelCount(), reference.milliseconds() / 1000.0);
    measureSize({timer, vtk, scene, options, size, path, reference, records, records.size()});
  }
  const render::GlLimits limits = timer.limits();
  return limits.renderer + " (" + limits.vendor + ", " + limits.version + ")";
}

int run(const Options& options) {
  std::vector<BenchRecord> records;
  MachineInfo machine;
  machine.cpu = cpuDescription();
  machine.date = QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
  for (const std::string& name : options.scenes) {
    const std::optional<BenchScene> scene = loadScene(name, options);
    if (!scene) {
      std::fprintf(stderr, "scene %s: skipped (no shared data)\n", name.c_str());
      continue;
    }
    machine.gl = measureScene(*scene, options, records);
  }
  PeerRatio::fillSameStep(records);
  QDir().mkpath(QString::fromStdString(options.out + "/plots"));
  bool written = ResultWriter::writeJson(options.out + "/results.json", machine, records) &&
                 ResultWriter::writeCsv(options.out + "/results.csv", records);
  const std::string table = "# diaphane-bench\n\n- GL: " + machine.gl + "\n- CPU: " + machine.cpu +
                            "\n- date: " + machine.date + "\n" + GoalSummary::markdown(records) +
                            ResultWriter::markdown(records);
  std::ofstream(options.out + "/results.md") << table;
  std::printf("%s", table.c_str());
  for (const std::string& name : options.scenes) {
    (void)ErrorTimePlot::write(options.out + "/plots/" + name + ".png", name, records);
  }
  return written ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  return guardedMain("diaphane-bench", [&] {
    const Options options = parseOptions(argc, argv);
    QGuiApplication application(argc, argv);
    return run(options);
  });
}
