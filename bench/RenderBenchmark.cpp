// Times the hybrid renderer on a real case and measures its error against the CPU reference.
//
//  1. Frame times per mode (meshes, hybrid, volume, mip, depth-complexity with the case's
//     opacities, and hybrid with every segment opaque, and at opacity 0.4, the scene OIT exists
//     for): W warm-up frames (llvmpipe compiles shader variants on first use), then N timed
//     frames; median and min/max of the wall time per frame (glFinish before and after
//     render()) and of the GPU pass times of FrameStatistics (GL timer queries), with the
//     fragment counts.
//  2. Run time against error, on the translucent hybrid scene at a smaller size: the corrected
//     resolve and the paper's variant at steps {2, 1, 0.5, 0.25} x the smallest voxel spacing
//     (jitter on), each 8-bit image against the CPU fine reference (fineStepMm, no jitter,
//     unquantised fragments); and the implementation error: the corrected renderer against the
//     reference at the GPU's exact sampling (same step and jitter seed, RGBA8 fragments).
//  3. The mesh level of detail on the error axis (MeshDetailTable).
//  4. Frame time against the occupied part of a generated volume, empty-space skipping on and
//     off (OccupancyScaling).
//
// The configurations of a table are rendered in turn, one frame each per round, each mode and
// variant on its own HybridRenderer, so that their ratios share whatever else the machine does.
// Prints markdown tables (and the machine) to stdout; --csv writes every row as CSV.
// Usage: diaphane-bench-render [--case PATH] [--size WxH] [--frames N] [--warmup N]
//                              [--error-size WxH] [--csv OUT.csv] [--images DIR]
//                              [--diagonal-band PX] [--no-timing] [--no-error] [--no-occupancy]
//                              [--no-mesh-detail]
// Needs a GL 4.5 context: QT_QPA_PLATFORM=xcb xvfb-run -a build/bench/diaphane-bench-render
#include <QDir>
#include <QGuiApplication>
#include <QImage>
#include <QOpenGLFunctions_4_5_Core>
#include <QOpenGLVersionFunctionsFactory>
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "BenchCommandLine.h"
#include "FetchRate.h"
#include "GlFrameTimer.h"
#include "MeshDetailTable.h"
#include "OccupancyScaling.h"
#include "RaySampleCount.h"
#include "geometry/MeshLevels.h"
#include "io/CaseLoader.h"
#include "model/Camera.h"
#include "model/Diagnostic.h"
#include "model/Diagnostics.h"
#include "model/LoadError.h"
#include "reference/ImageDifference.h"
#include "reference/ReferenceRenderer.h"
#include "render/FrameStatistics.h"
#include "render/HybridRenderer.h"
#include "render/OffscreenFramebuffer.h"
#include "render/OffscreenGlContext.h"
#include "render/RendererSettings.h"

using namespace diaphane;

namespace {

using bench::Clock;
using bench::Configuration;
using bench::millisecondsSince;
using bench::TimedRun;
using Summary = bench::TimingSummary;

constexpr float kTranslucentOpacity = 0.4F;
constexpr double kStepFactors[] = {2.0, 1.0, 0.5, 0.25};

struct Options {
  std::string casePath = DIAPHANE_DEMO_CASE_DEFAULT;
  glm::ivec2 size{640, 360};
  glm::ivec2 errorSize{320, 180};
  int frames = 15;
  int warmup = 3;
  std::string csvPath;
  std::string imageFolder;  // --images: the last frame of every row as PNG, to look at
  // --diagonal-band PX: the error is also given without the pixels within PX of the viewport's
  // diagonal from bottom left to top right, the seam of a viewport drawn as two triangles
  // (where the fragment-shader resolve once went wrong on llvmpipe); 0: not.
  double diagonalBand = 0.0;
  bool timing = true;
  bool error = true;
  bool occupancy = true;
  bool meshDetail = true;
  // --rows NAME;NAME: only these rows of the frame-time table (an experiment's quick A/B).
  std::vector<std::string> rows;
};

std::vector<std::string> splitRowNames(const std::string& text) {
  std::vector<std::string> names;
  std::istringstream in(text);
  for (std::string name; std::getline(in, name, ';');) {
    if (!name.empty()) names.push_back(name);
  }
  if (names.empty()) throw bench::UsageError("--rows takes row names separated by ';'");
  return names;
}

Options parseOptions(int argc, char** argv) {
  Options options;
  bench::forEachArgument(argc, argv,
                         [&](const std::string& argument, const bench::OptionValue& value) {
                           if (argument == "--case")
                             options.casePath = value();
                           else if (argument == "--size")
                             options.size = bench::parseSize(value());
                           else if (argument == "--error-size")
                             options.errorSize = bench::parseSize(value());
                           else if (argument == "--frames")
                             options.frames = bench::parseCount(value(), 1, 10000);
                           else if (argument == "--warmup")
                             options.warmup = bench::parseCount(value(), 0, 10000);
                           else if (argument == "--csv")
                             options.csvPath = value();
                           else if (argument == "--images")
                             options.imageFolder = value();
                           else if (argument == "--diagonal-band")
                             options.diagonalBand = bench::parseCount(value(), 0, 10000);
                           else if (argument == "--no-timing")
                             options.timing = false;
                           else if (argument == "--no-error")
                             options.error = false;
                           else if (argument == "--no-occupancy")
                             options.occupancy = false;
                           else if (argument == "--no-mesh-detail")
                             options.meshDetail = false;
                           else if (argument == "--rows")
                             options.rows = splitRowNames(value());
                           else
                             throw bench::UsageError("unknown option " + argument);
                         });
  return options;
}

// Milliseconds with a precision that suits their size.
std::string ms(double value) {
  const int decimals = value >= 100.0 ? 0 : value >= 10.0 ? 1 : 2;
  std::ostringstream text;
  text << std::fixed << std::setprecision(decimals) << value;
  return text.str();
}

std::string msRange(const Summary& s) {
  return ms(s.median) + " [" + ms(s.min) + "–" + ms(s.max) + "]";
}

std::string fixed(double value, int decimals) {
  if (std::isinf(value)) return "inf";
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

// Every row of every table, for --csv. Empty fields where a column does not apply.
class CsvWriter {
 public:
  void timing(const std::string& section, const std::string& row, const std::string& variant,
              double stepMm, double factor, glm::ivec2 size, int frames, const TimedRun& run) {
    Line line;
    line.section = section;
    line.row = row;
    line.variant = variant;
    line.fields = {num(stepMm), num(factor), std::to_string(size.x), std::to_string(size.y),
                   std::to_string(frames)};
    for (const Summary* s : {&run.wall, &run.depth, &run.list, &run.resolve, &run.gpuTotal}) {
      line.fields.push_back(num(s->median));
      line.fields.push_back(num(s->min));
      line.fields.push_back(num(s->max));
    }
    line.fields.push_back(std::to_string(run.last.fragments));
    line.fields.push_back(std::to_string(run.last.maxListLength));
    line.fields.push_back(num(run.last.meanListLength));
    line.fields.push_back(std::to_string(run.maxAttempts));
    line.fields.push_back(std::to_string(run.glErrors));
    lines_.push_back(line);
  }
  // Attaches an error measurement (and the one off the diagonal, if any) to the last row.
  void difference(const reference::ImageDifference& d,
                  const std::optional<reference::ImageDifference>& offDiagonal) {
    if (lines_.empty()) return;
    lines_.back().error = {num(d.rmse),
                           std::to_string(d.maxAbs),
                           std::to_string(d.percentile999),
                           std::isinf(d.psnr) ? "inf" : num(d.psnr),
                           num(d.fractionOver1),
                           num(d.fractionPixelsWithin1)};
    if (offDiagonal) {
      lines_.back().error.push_back(num(offDiagonal->rmse));
      lines_.back().error.push_back(std::to_string(offDiagonal->maxAbs));
      lines_.back().error.push_back(std::to_string(offDiagonal->percentile999));
      lines_.back().error.push_back(num(offDiagonal->fractionOver1));
    }
  }
  void reference(const std::string& row, double stepMm, glm::ivec2 size, double milliseconds) {
    Line line;
    line.section = "reference";
    line.row = row;
    line.variant = "cpu";
    line.fields = {num(stepMm),
                   "",
                   std::to_string(size.x),
                   std::to_string(size.y),
                   "1",
                   num(milliseconds),
                   num(milliseconds),
                   num(milliseconds)};
    lines_.push_back(line);
  }

  bool write(const std::string& path) const {
    std::ofstream out(path);
    out << "section,row,variant,step_mm,step_factor,width,height,frames,"
           "wall_ms_median,wall_ms_min,wall_ms_max,depth_ms_median,depth_ms_min,depth_ms_max,"
           "list_ms_median,list_ms_min,list_ms_max,resolve_ms_median,resolve_ms_min,"
           "resolve_ms_max,gpu_ms_median,gpu_ms_min,gpu_ms_max,fragments,max_list,mean_list,"
           "attempts,gl_errors,rmse_lsb,max_lsb,p999_lsb,psnr_db,fraction_over_1,"
           "fraction_pixels_within_1,off_diagonal_rmse_lsb,off_diagonal_max_lsb,"
           "off_diagonal_p999_lsb,off_diagonal_fraction_over_1\n";
    constexpr std::size_t kTimingFields = 5 + 15 + 5;
    for (const Line& line : lines_) {
      out << quoted(line.section) << ',' << quoted(line.row) << ',' << quoted(line.variant);
      for (std::size_t i = 0; i < kTimingFields; ++i) {
        out << ',' << (i < line.fields.size() ? line.fields[i] : "");
      }
      for (std::size_t i = 0; i < 10; ++i) {
        out << ',' << (i < line.error.size() ? line.error[i] : "");
      }
      out << '\n';
    }
    return static_cast<bool>(out);
  }

 private:
  struct Line {
    std::string section;
    std::string row;
    std::string variant;
    std::vector<std::string> fields;
    std::vector<std::string> error;
  };
  // A CSV field, in double quotes when it holds a comma or a quote.
  static std::string quoted(const std::string& field) {
    if (field.find_first_of(",\"") == std::string::npos) return field;
    std::string text = "\"";
    for (const char c : field) text += c == '"' ? std::string("\"\"") : std::string(1, c);
    return text + "\"";
  }
  static std::string num(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", value);
    return text;
  }
  std::vector<Line> lines_;
};

// Writes a top-down RGBA8 image as PNG under --images, when given.
void keepImage(const Options& options, const std::string& name, glm::ivec2 size,
               const std::vector<std::uint8_t>& rgba) {
  if (options.imageFolder.empty()) return;
  QDir().mkpath(QString::fromStdString(options.imageFolder));
  std::string file;
  for (const char c : name) {
    file += std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '.' ? c : '-';
  }
  const QImage image(rgba.data(), size.x, size.y, size.x * 4, QImage::Format_RGBA8888);
  (void)image.save(QString::fromStdString(options.imageFolder + "/" + file + ".png"), "PNG");
}

// The difference of two top-down RGBA8 images over the pixels farther than `band` pixels from
// the viewport's diagonal through its bottom-left and top-right corners.
std::optional<reference::ImageDifference> offDiagonal(const std::vector<std::uint8_t>& a,
                                                      const std::vector<std::uint8_t>& b,
                                                      glm::ivec2 size, double band) {
  if (band <= 0.0) return std::nullopt;
  std::vector<std::uint8_t> keptA;
  std::vector<std::uint8_t> keptB;
  const double slope = static_cast<double>(size.y) / size.x;
  const double perpendicular = std::sqrt(1.0 + slope * slope);
  for (int row = 0; row < size.y; ++row) {
    const double y = size.y - row - 0.5;  // bottom-up pixel centre
    for (int x = 0; x < size.x; ++x) {
      if (std::abs(y - (x + 0.5) * slope) / perpendicular <= band) continue;
      const auto first = static_cast<std::size_t>(4 * (row * size.x + x));
      keptA.insert(keptA.end(), a.begin() + static_cast<std::ptrdiff_t>(first),
                   a.begin() + static_cast<std::ptrdiff_t>(first + 4));
      keptB.insert(keptB.end(), b.begin() + static_cast<std::ptrdiff_t>(first),
                   b.begin() + static_cast<std::ptrdiff_t>(first + 4));
    }
  }
  return reference::ImageDifference::between(keptA, keptB);
}

std::string rmseMaxP999(const reference::ImageDifference& d) {
  return fixed(d.rmse, 2) + " / " + std::to_string(d.maxAbs) + " / " +
         std::to_string(d.percentile999);
}

std::string ratio(double numerator, double denominator) {
  return denominator > 0.0 ? fixed(numerator / denominator, 1) : "–";
}

// Writes |a - b| x 8 per channel (the amplified difference) under --images, when given.
void keepDifference(const Options& options, const std::string& name, glm::ivec2 size,
                    const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  if (options.imageFolder.empty()) return;
  std::vector<std::uint8_t> difference(a.size(), 255);
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    if (i % 4 == 3) continue;
    difference[i] = static_cast<std::uint8_t>(std::min(255, 8 * std::abs(int{a[i]} - int{b[i]})));
  }
  keepImage(options, name, size, difference);
}

Camera anteriorCamera(const Case& shownCase) {
  return *Camera::named("anterior", shownCase.sceneBounds());
}

struct ModeRow {
  const char* name;
  RenderMode mode;
  float opacity;       // every segment's opacity; < 0: the case's own
  bool reuse = false;  // RendererSettings::reuseUnchangedFrames: the same inputs every frame
  bool transparentVolume = false;  // a transfer function at opacity 0 everywhere
  bool skipTransparentVolume = true;
  bool liverRoi = false;  // a ROI around the liver that clips the meshes
  bool skipMeshesOutsideRoi = true;
  bool skipEmptyBricks = true;
  bool reuseLists = false;  // RendererSettings::reuseUnchangedLists: the same camera every frame
  int localSort = 0;        // RendererSettings::localSortCapacity; 0: automatic
  bool earlyStop = true;
  bool skipListsForOpaque = true;
};

// The liver's box plus 2 mm (or the middle third of the scene), clipping the meshes.
RegionOfInterest liverRoi(const Case& shownCase) {
  Bounds box = shownCase.sceneBounds();
  const glm::dvec3 third = (box.max - box.min) / 3.0;
  box = {box.min + third, box.max - third, false};
  for (const Segment& segment : shownCase.segments) {
    if (segment.name == "Liver" && segment.mesh) box = segment.mesh->bounds();
  }
  RegionOfInterest roi;
  roi.enabled = true;
  roi.clipMeshes = true;
  roi.center = 0.5 * (box.min + box.max);
  roi.halfSize = 0.5 * (box.max - box.min) + glm::dvec3(2.0);
  return roi;
}

// The resolve against the machine's trilinear fetch rate: its samples per second (those of a
// march without skipping or early stop, RaySampleCount) over the GL timer's resolve time.
void printThroughput(bench::GlFrameTimer& bench, const Case& shownCase, const Options& options,
                     const std::vector<const char*>& names,
                     const std::vector<Configuration>& configurations,
                     const std::vector<TimedRun>& runs) {
  if (!shownCase.volume) return;
  constexpr int kFetchSamples = 256;
  const bench::FetchRateResult fetch = bench::FetchRate::measure(
      bench.functions(), shownCase.volume, options.size, kFetchSamples, 5);
  const Camera camera = anteriorCamera(shownCase);
  const glm::dmat4 viewProjection = bench.projection(camera, options.size) * camera.view();
  const std::uint64_t samples = bench::RaySampleCount::of(
      shownCase, shownCase.visualState, viewProjection, options.size, bench.defaultStepMm());
  std::printf(
      "\n### Resolve throughput\n\nTrilinear fetch rate: %.1f M fetches/s (%d x %d rays of %d "
      "R32F fetches through the case's volume texture, median of 5 dispatches, %.1f ms). The "
      "rays of a frame hold %.2f M samples at the default step (inside the volume box, before "
      "skipping and early stop; fewer in the rows with a ROI); a resolve's effective rate is its "
      "rays' samples over its GL time.\n\n",
      fetch.perSecond() / 1e6, options.size.x, options.size.y, kFetchSamples, fetch.medianMs,
      static_cast<double>(samples) / 1e6);
  std::printf("| mode | resolve ms | effective M samples/s | share of the fetch rate |\n");
  std::printf("|---|---|---|---|\n");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (!runs[i].last.volumeMarched || !(runs[i].resolve.median > 0.0)) continue;  // reused frame
    // A row's own ROI shortens its rays.
    const VisualState& rowState = configurations[i].state;
    const std::uint64_t rowSamples =
        rowState.roi == shownCase.visualState.roi
            ? samples
            : bench::RaySampleCount::of(shownCase, rowState, viewProjection, options.size,
                                        bench.defaultStepMm());
    const double rate = static_cast<double>(rowSamples) / (runs[i].resolve.median / 1000.0);
    std::printf("| %s | %s | %.1f | %.1f %% |\n", names[i], ms(runs[i].resolve.median).c_str(),
                rate / 1e6, 100.0 * rate / fetch.perSecond());
  }
}

// The rows of the frame-time table, in its order.
const std::vector<ModeRow>& frameTimeRows() {
  static const std::vector<ModeRow> rows = {
      {"meshes", RenderMode::MeshesOnly, -1.0F},
      {"hybrid", RenderMode::Hybrid, -1.0F},
      {"hybrid, opaque (1.0)", RenderMode::Hybrid, 1.0F},
      {.name = "hybrid, opaque (1.0), through the lists",
       .mode = RenderMode::Hybrid,
       .opacity = 1.0F,
       .skipListsForOpaque = false},
      {"hybrid, translucent (0.4)", RenderMode::Hybrid, kTranslucentOpacity},
      {"volume", RenderMode::VolumeOnly, -1.0F},
      {"mip", RenderMode::MaximumIntensity, -1.0F},
      {"depth-complexity", RenderMode::DepthComplexity, -1.0F},
      {"hybrid, unchanged inputs (frame reused)", RenderMode::Hybrid, -1.0F, true},
      {"hybrid, transparent TF, marched", RenderMode::Hybrid, -1.0F, false, true, false},
      {"hybrid, transparent TF, not marched", RenderMode::Hybrid, -1.0F, false, true, true},
      {"hybrid, liver ROI clipping meshes, all drawn", RenderMode::Hybrid, -1.0F, false, false,
       true, true, false},
      {"hybrid, liver ROI clipping meshes, outside not drawn", RenderMode::Hybrid, -1.0F, false,
       false, true, true, true},
      {.name = "hybrid, every brick sampled",
       .mode = RenderMode::Hybrid,
       .opacity = -1.0F,
       .skipEmptyBricks = false},
      {.name = "volume, every brick sampled",
       .mode = RenderMode::VolumeOnly,
       .opacity = -1.0F,
       .skipEmptyBricks = false},
      // What a window, transfer-function or colour drag costs: the camera and meshes stay, so
      // the lists are kept and only the resolve runs.
      {.name = "hybrid, lists kept (camera and meshes unchanged)",
       .mode = RenderMode::Hybrid,
       .opacity = -1.0F,
       .reuseLists = true},
      {.name = "hybrid, no early stop",
       .mode = RenderMode::Hybrid,
       .opacity = -1.0F,
       .earlyStop = false},
      // The local sort's size, fixed (the rows above choose it from the last frame's lists).
      {.name = "hybrid, local sort 16",
       .mode = RenderMode::Hybrid,
       .opacity = -1.0F,
       .localSort = 16},
      {.name = "hybrid, local sort 32",
       .mode = RenderMode::Hybrid,
       .opacity = -1.0F,
       .localSort = 32},
      {.name = "hybrid, local sort 64",
       .mode = RenderMode::Hybrid,
       .opacity = -1.0F,
       .localSort = 64},
      {.name = "hybrid, local sort 128",
       .mode = RenderMode::Hybrid,
       .opacity = -1.0F,
       .localSort = 128},
      {.name = "hybrid, translucent (0.4), local sort 16",
       .mode = RenderMode::Hybrid,
       .opacity = kTranslucentOpacity,
       .localSort = 16},
      {.name = "hybrid, translucent (0.4), local sort 64",
       .mode = RenderMode::Hybrid,
       .opacity = kTranslucentOpacity,
       .localSort = 64},
  };
  return rows;
}

// Refuses, before the case is loaded, a --rows name the frame-time table lacks, naming it.
void checkRowNames(const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    const auto& rows = frameTimeRows();
    if (std::none_of(rows.begin(), rows.end(),
                     [&name](const ModeRow& row) { return name == row.name; })) {
      std::string known;
      for (const ModeRow& row : rows) known += std::string(known.empty() ? "" : "; ") + row.name;
      throw bench::UsageError("--rows: the frame-time table has no row \"" + name +
                              "\" (its rows: " + known + ")");
    }
  }
}

// The rows named by --rows (checkRowNames), in the table's order; all of them when none is
// named.
std::vector<ModeRow> chosenRows(const std::vector<std::string>& names) {
  std::vector<ModeRow> rows;
  for (const ModeRow& row : frameTimeRows()) {
    if (names.empty() || std::find(names.begin(), names.end(), row.name) != names.end())
      rows.push_back(row);
  }
  return rows;
}

// The row the "vs hybrid" column divides by: "hybrid", or the first row when it was left out.
std::size_t hybridRowIndex(const std::vector<ModeRow>& rows) {
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (std::string(rows[i].name) == "hybrid") return i;
  }
  return 0;
}

void printTiming(bench::GlFrameTimer& bench, const Case& shownCase, const Options& options,
                 CsvWriter& csv) {
  const std::vector<ModeRow> rows = chosenRows(options.rows);
  std::printf("\n## Frame times, %d x %d, step %.3g mm (default), %d warm-up + %d timed frames\n\n",
              options.size.x, options.size.y, bench.defaultStepMm(), options.warmup,
              options.frames);
  std::printf(
      "Rows without an opacity use the case's segment opacities. "
      "Median [min–max] in ms. The modes are rendered in turn, one frame each per round "
      "(one renderer each). Wall: glFinish, render(), glFinish. GPU passes: the GL timer "
      "queries of FrameStatistics.\n\n");
  std::printf(
      "| mode | wall | vs hybrid | depth pre-pass | list pass | resolve | GPU total | "
      "fragments | max list | mean list | attempts | frame-to-frame max LSB | bricks sampled | "
      "local sort |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<Configuration> configurations;
  for (const ModeRow& row : rows) {
    Configuration configuration;
    configuration.renderer = configurations.size();  // one renderer per mode
    configuration.state = shownCase.visualState;
    configuration.state.renderMode = row.mode;
    if (row.opacity >= 0.0F) {
      for (SegmentAppearance& look : configuration.state.segments) look.opacity = row.opacity;
    }
    configuration.settings.reuseUnchangedFrames = row.reuse;
    configuration.settings.reuseUnchangedLists = row.reuseLists;
    configuration.settings.localSortCapacity = row.localSort;
    configuration.settings.earlyStop = row.earlyStop;
    configuration.settings.skipListsForOpaqueMeshes = row.skipListsForOpaque;
    configuration.settings.skipTransparentVolume = row.skipTransparentVolume;
    configuration.settings.skipMeshesOutsideRoi = row.skipMeshesOutsideRoi;
    configuration.settings.skipEmptyBricks = row.skipEmptyBricks;
    if (row.liverRoi) configuration.state.roi = liverRoi(shownCase);
    if (row.transparentVolume) {
      for (TransferFunctionPoint& point : configuration.state.transferFunction.points)
        point.rgba.a = 0.0F;
    }
    configurations.push_back(std::move(configuration));
  }
  const double step = bench.defaultStepMm();
  const std::vector<TimedRun> runs = bench.time(
      configurations, options.size, {anteriorCamera(shownCase)}, options.warmup, options.frames);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    csv.timing("frame", rows[i].name, "corrected", step, 0.5, options.size, options.frames,
               runs[i]);
    keepImage(options, std::string("frame-") + rows[i].name, options.size, runs[i].image);
  }
  const double hybridMedian = runs[hybridRowIndex(rows)].wall.median;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const TimedRun& run = runs[i];
    std::printf(
        "| %s | %s | %.2f | %s | %s | %s | %s | %llu | %u | %.2f | %d | %d | %.1f %% | %d |\n",
        rows[i].name, msRange(run.wall).c_str(), run.wall.median / hybridMedian,
        msRange(run.depth).c_str(), msRange(run.list).c_str(), msRange(run.resolve).c_str(),
        msRange(run.gpuTotal).c_str(), static_cast<unsigned long long>(run.last.fragments),
        run.last.maxListLength, run.last.meanListLength, run.maxAttempts, run.frameToFrameMaxAbs,
        100.0 * run.last.sampledBrickFraction, run.last.localSortCapacity);
  }
  std::vector<const char*> names;
  for (const ModeRow& row : rows) names.push_back(row.name);
  printThroughput(bench, shownCase, options, names, configurations, runs);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (runs[i].glErrors > 0) {
      std::printf("\nWARNING: %s: %u GL error(s)\n", rows[i].name, runs[i].glErrors);
    }
    if (runs[i].last.fallbackActive) {
      std::printf("\nWARNING: %s: node budget fallback, %zu segment(s) left out\n", rows[i].name,
                  runs[i].last.omittedSegments.size());
    }
  }
}

void printError(bench::GlFrameTimer& bench, const Case& shownCase, const Options& options,
                CsvWriter& csv) {
  const Volume* volume = shownCase.volume.get();
  const glm::dvec3 spacing = volume->spacing();
  const double smallest = std::min({spacing.x, spacing.y, spacing.z});
  const glm::ivec2 size = options.errorSize;
  VisualState state = shownCase.visualState;
  state.renderMode = RenderMode::Hybrid;
  for (SegmentAppearance& look : state.segments) look.opacity = kTranslucentOpacity;
  const Camera camera = *Camera::named("anterior", shownCase.sceneBounds());
  const glm::dmat4 view = camera.view();
  const glm::dmat4 projection = bench.projection(camera, size);

  const reference::ReferenceRenderer reference(shownCase);
  reference::ReferenceSettings fine;
  fine.stepMm = reference::ReferenceRenderer::fineStepMm(volume);
  Clock::time_point start = Clock::now();
  const std::vector<std::uint8_t> fineImage =
      reference.render(state, view, projection, size, fine).toRgba8TopDown();
  const double fineMs = millisecondsSince(start);
  csv.reference("fine", fine.stepMm, size, fineMs);
  keepImage(options, "reference-fine", size, fineImage);

  struct Measured {
    TimedRun run;
    reference::ImageDifference difference;
    std::optional<reference::ImageDifference> offDiagonal;
  };
  // All eight configurations in turn, frame by frame: the corrected resolve on one renderer, the
  // paper's on another (switching the variant of one renderer would recompile its program).
  std::vector<Configuration> configurations;
  for (const bool paperVariant : {false, true}) {
    for (const double factor : kStepFactors) {
      Configuration configuration;
      configuration.renderer = paperVariant ? 1 : 0;
      configuration.state = state;
      configuration.settings.stepMm = factor * smallest;
      configuration.settings.jitter = true;
      configuration.settings.paperVariant = paperVariant;
      configuration.settings.reuseUnchangedFrames = false;
      configuration.settings.reuseUnchangedLists = false;
      configurations.push_back(std::move(configuration));
    }
  }
  std::vector<TimedRun> runs =
      bench.time(configurations, size, {camera}, options.warmup, options.frames);
  std::vector<Measured> corrected;
  std::vector<Measured> paper;
  for (std::size_t i = 0; i < configurations.size(); ++i) {
    const render::RendererSettings& settings = configurations[i].settings;
    const bool paperVariant = settings.paperVariant;
    const double factor = kStepFactors[i % std::size(kStepFactors)];
    Measured measured;
    measured.run = std::move(runs[i]);
    measured.difference = reference::ImageDifference::between(measured.run.image, fineImage);
    measured.offDiagonal = offDiagonal(measured.run.image, fineImage, size, options.diagonalBand);
    const char* variant = paperVariant ? "paper" : "corrected";
    csv.timing("error", "hybrid, translucent (0.4)", variant, settings.stepMm, factor, size,
               options.frames, measured.run);
    csv.difference(measured.difference, measured.offDiagonal);
    keepImage(options, std::string("error-") + variant + "-" + std::to_string(factor), size,
              measured.run.image);
    keepDifference(options,
                   std::string("difference-fine-") + variant + "-" + std::to_string(factor), size,
                   measured.run.image, fineImage);
    (paperVariant ? paper : corrected).push_back(std::move(measured));
  }

  std::printf("\n## Run time against error, hybrid translucent (0.4), %d x %d, jitter on\n\n",
              size.x, size.y);
  std::printf(
      "Error of the 8-bit image against the CPU fine reference (step %.4g mm = 1/8 of the "
      "smallest spacing %.3g mm, no jitter, unquantised fragments; %.1f s on the CPU), in "
      "LSB: RMSE / max / p99.9. Frame time: median [min–max] ms of %d frames after %d "
      "warm-up, the eight configurations rendered in turn.\n\n",
      fine.stepMm, smallest, fineMs / 1000.0, options.frames, options.warmup);
  const bool band = options.diagonalBand > 0.0;
  if (band) {
    std::printf(
        "Off the diagonal: the same without the pixels within %g px of the viewport's "
        "bottom-left to top-right diagonal.\n\n",
        options.diagonalBand);
  }
  std::printf(
      "| step mm | × spacing | corrected ms | paper ms | paper/corrected time | "
      "corrected RMSE / max / p99.9 | paper RMSE / max / p99.9 | "
      "paper/corrected RMSE |%s\n",
      band ? " off the diagonal: corrected | paper | paper/corrected RMSE |" : "");
  std::printf("|---|---|---|---|---|---|---|---|%s\n", band ? "---|---|---|" : "");
  for (std::size_t i = 0; i < std::size(kStepFactors); ++i) {
    const Measured& c = corrected[i];
    const Measured& p = paper[i];
    std::printf("| %.3g | %.2g | %s | %s | %.2f | %s | %s | %s |", kStepFactors[i] * smallest,
                kStepFactors[i], msRange(c.run.wall).c_str(), msRange(p.run.wall).c_str(),
                p.run.wall.median / c.run.wall.median, rmseMaxP999(c.difference).c_str(),
                rmseMaxP999(p.difference).c_str(),
                ratio(p.difference.rmse, c.difference.rmse).c_str());
    if (c.offDiagonal && p.offDiagonal) {
      std::printf(" %s | %s | %s |", rmseMaxP999(*c.offDiagonal).c_str(),
                  rmseMaxP999(*p.offDiagonal).c_str(),
                  ratio(p.offDiagonal->rmse, c.offDiagonal->rmse).c_str());
    }
    std::printf("\n");
  }

  // The implementation error: the same sampling on both sides, so only the implementation
  // (float vs double, the early stop, the GPU's arithmetic) differs.
  std::printf(
      "\n## Implementation error, corrected renderer vs the reference at the GPU's "
      "sampling, %d x %d\n\n",
      size.x, size.y);
  std::printf(
      "Same step, jitter on with the same seed, RGBA8 fragment colours "
      "(quantizeFragments). The default step is half the smallest spacing.\n\n");
  std::printf(
      "| step mm | × spacing | RMSE | max | p99.9 | values > 1 LSB | "
      "pixels within 1 LSB | reference s |%s\n",
      band ? " off the diagonal: RMSE / max / p99.9 | values > 1 LSB |" : "");
  std::printf("|---|---|---|---|---|---|---|---|%s\n", band ? "---|---|" : "");
  for (std::size_t i = 0; i < std::size(kStepFactors); ++i) {
    const double defaultStep = reference::ReferenceRenderer::defaultStepMm(volume);
    const bool isDefault = std::abs(kStepFactors[i] * smallest - defaultStep) < 1e-9;
    const TimedRun& run = corrected[i].run;
    reference::ReferenceSettings matched;
    matched.stepMm = kStepFactors[i] * smallest;
    matched.jitter = true;
    matched.jitterSeed = render::RendererSettings{}.jitterSeed;
    matched.quantizeFragments = true;
    start = Clock::now();
    const std::vector<std::uint8_t> matchedImage =
        reference.render(state, view, projection, size, matched).toRgba8TopDown();
    const double matchedMs = millisecondsSince(start);
    const reference::ImageDifference d =
        reference::ImageDifference::between(run.image, matchedImage);
    const std::optional<reference::ImageDifference> dOff =
        offDiagonal(run.image, matchedImage, size, options.diagonalBand);
    csv.timing("implementation", "hybrid, translucent (0.4)", "corrected", matched.stepMm,
               kStepFactors[i], size, options.frames, run);
    csv.difference(d, dOff);
    keepImage(options, "reference-matched-" + std::to_string(kStepFactors[i]), size, matchedImage);
    keepDifference(options, "difference-matched-" + std::to_string(kStepFactors[i]), size,
                   run.image, matchedImage);
    std::printf("| %.3g%s | %.2g | %s | %d | %d | %.3f %% | %.3f %% | %.1f |", matched.stepMm,
                isDefault ? " (default)" : "", kStepFactors[i], fixed(d.rmse, 3).c_str(), d.maxAbs,
                d.percentile999, 100.0 * d.fractionOver1, 100.0 * d.fractionPixelsWithin1,
                matchedMs / 1000.0);
    if (dOff) {
      std::printf(" %s / %d / %d | %.3f %% |", fixed(dOff->rmse, 3).c_str(), dOff->maxAbs,
                  dOff->percentile999, 100.0 * dOff->fractionOver1);
    }
    std::printf("\n");
  }
}

int run(const Options& options) {
  Diagnostics diagnostics;
  Case shownCase = CaseLoader::open({options.casePath}, diagnostics);
  shownCase.syncAppearances();
  const Clock::time_point levelsStart = Clock::now();
  MeshLevels::buildFor(shownCase, std::thread::hardware_concurrency());
  const double levelsBuiltMs = millisecondsSince(levelsStart);
  bench::GlFrameTimer bench(shownCase);
  const render::GlLimits limits = bench.limits();

  std::size_t triangles = 0;
  for (const Segment& segment : shownCase.segments) triangles += segment.mesh->triangleCount();
  std::printf("# diaphane-bench-render\n\n");
  std::printf("- GL: %s (%s, %s)\n", limits.renderer.c_str(), limits.vendor.c_str(),
              limits.version.c_str());
  std::printf("- CPU: %s\n", bench::cpuDescription().c_str());
  // The file name only: the output goes into docs, which name no paths of the machine.
  std::printf("- case: %s (%s)", shownCase.name.c_str(),
              std::filesystem::path(options.casePath).filename().c_str());
  if (shownCase.volume) {
    const glm::ivec3 d = shownCase.volume->dimensions();
    const glm::dvec3 s = shownCase.volume->spacing();
    std::printf(", volume %d x %d x %d at %.3g x %.3g x %.3g mm", d.x, d.y, d.z, s.x, s.y, s.z);
  }
  std::size_t opaque = 0;
  for (const SegmentAppearance& look : shownCase.visualState.segments) {
    if (look.opacity >= 1.0F) ++opaque;
  }
  std::printf(", %zu segments (%zu opaque as loaded), %zu triangles; camera: anterior\n",
              shownCase.segments.size(), opaque, triangles);

  CsvWriter csv;
  if (options.timing) printTiming(bench, shownCase, options, csv);
  if (options.error) {
    if (shownCase.volume)
      printError(bench, shownCase, options, csv);
    else
      std::printf("\n(no volume: no error measurement)\n");
  }
  if (options.meshDetail)
    bench::MeshDetailTable(options.size, options.warmup, options.frames)
        .run(bench, shownCase, levelsBuiltMs);
  // Each frame of its full-volume rows takes about 2 s on llvmpipe: a shorter run.
  if (options.occupancy)
    bench::OccupancyScaling(options.size, std::min(options.warmup, 1), std::min(options.frames, 5))
        .run();
  if (!options.csvPath.empty() && !csv.write(options.csvPath)) {
    std::fprintf(stderr, "diaphane-bench-render: cannot write %s\n", options.csvPath.c_str());
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return bench::guardedMain("diaphane-bench-render", [&] {
    const Options options = parseOptions(argc, argv);
    checkRowNames(options.rows);
    QGuiApplication application(argc, argv);
    return run(options);
  });
}
