#include "RenderCommand.h"

#include <QGuiApplication>
#include <QImage>
#include <QOpenGLFunctions_4_5_Core>
#include <QOpenGLVersionFunctionsFactory>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <thread>

#include "geometry/MeshLevels.h"
#include "io/CameraFile.h"
#include "io/CaseLoader.h"
#include "model/Diagnostic.h"
#include "model/LoadError.h"
#include "render/HybridRenderer.h"
#include "render/OffscreenFramebuffer.h"
#include "render/OffscreenGlContext.h"
#include "util/AtomicFileWriter.h"
#include "util/ImageSize.h"

namespace diaphane::app {
namespace {

struct RenderRequest {
  std::string input;
  std::string output;
  glm::ivec2 size{640, 360};
  std::optional<RenderMode> mode;
  double stepMm = 0.0;
  double meshDetailPixels = 0.0;  // RendererSettings::meshDetailPixels; 0: the full meshes
  bool preintegrated = false;     // RendererSettings::preintegrated
  std::string camera;  // a named view or a camera JSON file; empty: the case's, else anterior
  std::string statsPath;
};

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

glm::ivec2 parseSize(const std::string& text) {
  const auto size = parseImageSize(text);
  if (!size) throw UsageError("--size takes WxH, e.g. 640x360 (1..16384 each)");
  return *size;
}

// A number in [low, high], the whole text; else the usage error `problem`.
double parseNumberIn(const std::string& text, double low, double high, const char* problem) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !(value >= low && value <= high))
    throw UsageError(problem);
  return value;
}

RenderRequest parseArguments(const std::vector<std::string>& arguments) {
  RenderRequest request;
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    const std::string& argument = arguments[i];
    const auto value = [&]() -> const std::string& {
      if (i + 1 >= arguments.size()) throw UsageError(argument + " needs a value");
      return arguments[++i];
    };
    if (argument == "--out")
      request.output = value();
    else if (argument == "--size")
      request.size = parseSize(value());
    else if (argument == "--step")
      request.stepMm =
          parseNumberIn(value(), 0.01, 100.0, "--step takes millimetres between 0.01 and 100");
    else if (argument == "--mesh-detail")
      request.meshDetailPixels = parseNumberIn(
          value(), 0.0, 16.0, "--mesh-detail takes pixels between 0 (the full meshes) and 16");
    else if (argument == "--preintegrated")
      request.preintegrated = true;
    else if (argument == "--camera")
      request.camera = value();
    else if (argument == "--stats")
      request.statsPath = value();
    else if (argument == "--mode") {
      RenderMode mode{};
      if (!parseRenderMode(value(), mode)) {
        throw UsageError("--mode takes meshes, hybrid, volume, mip or depth-complexity");
      }
      request.mode = mode;
    } else if (!argument.empty() && argument[0] == '-') {
      throw UsageError("unknown option " + argument);
    } else if (request.input.empty()) {
      request.input = argument;
    } else {
      throw UsageError("give one case or data path");
    }
  }
  if (request.input.empty()) throw UsageError("no case or data path given");
  if (request.output.empty()) throw UsageError("--out image.png is required");
  return request;
}

Camera chooseCamera(const RenderRequest& request, const Case& shownCase) {
  const Bounds bounds = shownCase.sceneBounds();
  const double aspect = static_cast<double>(request.size.x) / request.size.y;
  if (!request.camera.empty()) {
    if (const auto named = Camera::named(request.camera, bounds, aspect)) return *named;
    if (std::filesystem::exists(request.camera)) return CameraFile::read(request.camera);
    throw UsageError(
        "--camera takes anterior, posterior, left, right, superior, inferior or a "
        "camera JSON file; '" +
        request.camera + "' is neither");
  }
  if (shownCase.visualState.camera) return *shownCase.visualState.camera;
  return *Camera::named("anterior", bounds, aspect);
}

std::string statisticsJson(const render::FrameStatistics& s, const RenderRequest& request,
                           double stepMm, const render::GlLimits& limits) {
  nlohmann::json omitted = nlohmann::json::array();
  for (const std::size_t segment : s.omittedSegments) omitted.push_back(segment);
  const nlohmann::json document{
      {"width", request.size.x},
      {"height", request.size.y},
      {"stepMm", stepMm},
      {"preintegrated", request.preintegrated},
      {"fragments", s.fragments},
      {"fragmentsNeeded", s.fragmentsNeeded},
      {"maxListLength", s.maxListLength},
      {"meanListLength", s.meanListLength},
      {"nodeCapacity", s.nodeCapacity},
      {"nodeBytes", s.nodeBytes},
      {"nodeChunks", s.nodeChunks},
      {"textureBytes", s.textureBytes},
      {"meshBytes", s.meshBytes},
      {"depthPassMs", s.depthPassMs},
      {"listPassMs", s.listPassMs},
      {"resolvePassMs", s.resolvePassMs},
      {"totalGpuMs", s.totalGpuMs},
      {"attempts", s.attempts},
      {"fallbackActive", s.fallbackActive},
      {"pixelsPastLayerLimit", s.pixelsPastLayerLimit},
      {"omittedSegments", omitted},
      {"glErrors", s.glErrors},
      {"volumeMarched", s.volumeMarched},
      {"segmentsDrawn", s.segmentsDrawn},
      {"trianglesDrawn", s.trianglesDrawn},
      {"segmentsCoarser", s.segmentsCoarser},
      {"sampledBrickFraction", s.sampledBrickFraction},
      {"listsReused", s.listsReused},
      {"opaqueSurfacesOnly", s.opaqueSurfacesOnly},
      {"localSortCapacity", s.localSortCapacity},
      {"volumeResampled", s.volumeResampled},
      {"gpuMemoryFailure", s.gpuMemoryFailure ? gpuResourceName(s.gpuMemoryFailure->resource) : ""},
      {"frameSkipped", s.frameSkipped},
      {"glRenderer", limits.renderer}};
  return document.dump(2) + "\n";
}

// What the GPU's limits changed in the image, said the way the 3D view's label says it.
void reportGpuLimits(const render::HybridRenderer& renderer) {
  if (const auto& resampling = renderer.volumeResampling()) {
    std::fprintf(stderr,
                 "diaphane render: the volume (%d x %d x %d) exceeds the GPU's limits; shown "
                 "resampled to %d x %d x %d\n",
                 resampling->original.x, resampling->original.y, resampling->original.z,
                 resampling->shown.x, resampling->shown.y, resampling->shown.z);
  }
  if (const auto& failure = renderer.gpuMemoryFailure()) {
    std::fprintf(stderr, "diaphane render: the GPU ran out of memory (%s, %.0f MiB)\n",
                 gpuResourceName(failure->resource),
                 static_cast<double>(failure->bytes) / 1048576.0);
  }
}

// Volume and MIP modes draw the volume alone: without one the image would only be black.
bool hasWhatTheModeShows(RenderMode mode, const Case& shownCase) {
  const bool volumeAlone = mode == RenderMode::VolumeOnly || mode == RenderMode::MaximumIntensity;
  return !volumeAlone || shownCase.volume != nullptr;
}

void reportNothingToShow(const RenderRequest& request, RenderMode mode) {
  std::fprintf(stderr,
               "diaphane render: %s: %s %s needs a volume, and none is loaded; use --mode meshes, "
               "or give a case or data with an image\n",
               request.input.c_str(), request.mode ? "--mode" : "the case's render mode",
               renderModeName(mode));
}

int renderCase(const RenderRequest& request) {
  Diagnostics diagnostics;
  Case shownCase = CaseLoader::open({request.input}, diagnostics);
  shownCase.syncAppearances();
  if (request.meshDetailPixels > 0.0)
    MeshLevels::buildFor(shownCase, std::thread::hardware_concurrency());
  VisualState state = shownCase.visualState;
  if (request.mode) state.renderMode = *request.mode;
  if (!hasWhatTheModeShows(state.renderMode, shownCase)) {
    reportNothingToShow(request, state.renderMode);
    return 1;
  }
  const Camera camera = chooseCamera(request, shownCase);

  // Only the GL context needs Qt: errors above come without a display.
  int argc = 1;
  char name[] = "diaphane";
  char* argv[] = {name, nullptr};
  const QGuiApplication application(argc, argv);
  render::OffscreenGlContext context;
  if (!context.isValid()) {
    std::fprintf(stderr, "diaphane render: %s\n", context.error().c_str());
    return 1;
  }
  render::HybridRenderer renderer;
  if (!renderer.setCase(shownCase)) {
    std::fprintf(stderr, "diaphane render: %s: %s\n", request.input.c_str(),
                 renderer.sceneError().c_str());
    return 1;
  }
  render::RendererSettings settings;
  settings.stepMm = request.stepMm;
  settings.meshDetailPixels = request.meshDetailPixels;
  settings.preintegrated = request.preintegrated;
  renderer.setSettings(settings);
  render::OffscreenFramebuffer target(*context.functions(), request.size);
  const double aspect = static_cast<double>(request.size.x) / request.size.y;
  renderer.render(state, camera.view(), camera.projection(aspect, shownCase.sceneBounds()),
                  target.id(), request.size);
  const std::vector<std::uint8_t> pixels = target.readRgba8TopDown();
  const QImage image(pixels.data(), request.size.x, request.size.y, request.size.x * 4,
                     QImage::Format_RGBA8888);
  if (!image.save(QString::fromStdString(request.output), "PNG")) {
    std::fprintf(stderr, "diaphane render: cannot write %s\n", request.output.c_str());
    return 1;
  }
  const render::FrameStatistics& statistics = renderer.statistics();
  if (!request.statsPath.empty()) {
    AtomicFileWriter::write(
        request.statsPath,
        statisticsJson(statistics, request, renderer.stepMm(), renderer.limits()));
  }
  if (statistics.fallbackActive) {
    std::fprintf(stderr,
                 "diaphane render: the node budget was too small; %zu segment(s) left out\n",
                 statistics.omittedSegments.size());
  }
  reportGpuLimits(renderer);
  if (statistics.glErrors != 0) {
    // The image is written all the same, so that a failing frame can be looked at.
    std::fprintf(stderr, "diaphane render: the frame raised %u GL error(s)\n", statistics.glErrors);
    return 1;
  }
  return 0;
}

}  // namespace

int runRender(const std::vector<std::string>& arguments) {
  try {
    return renderCase(parseArguments(arguments));
  } catch (const UsageError& error) {
    std::fprintf(stderr, "diaphane render: %s\n", error.what());
    return 2;
  } catch (const LoadError& error) {
    std::fprintf(stderr, "diaphane render: %s\n", describe(error.diagnostic()).c_str());
    return 1;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "diaphane render: %s\n", error.what());
    return 1;
  }
}

}  // namespace diaphane::app
