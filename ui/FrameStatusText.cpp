#include "ui/FrameStatusText.h"

#include <algorithm>
#include <cmath>

#include "render/NodeBuffer.h"

namespace diaphane::ui {
namespace {

QString megabytes(std::uint64_t bytes) {
  return QString::number(static_cast<double>(bytes) / (1 << 20), 'f', 1);
}

}  // namespace

FrameStatusText FrameStatusText::describe(const render::FrameStatistics& statistics) {
  if (statistics.fallbackActive) {
    return {tr("Too many transparent layers for the GPU memory budget: %n segment(s) not drawn",
               nullptr, static_cast<int>(statistics.omittedSegments.size())),
            true};
  }
  if (statistics.pixelsPastLayerLimit > 0) {
    return {tr("%n pixel(s) with more than 4096 layers: the deepest may be missing", nullptr,
               static_cast<int>(statistics.pixelsPastLayerLimit)),
            true};
  }
  if (statistics.opaqueSurfacesOnly) {
    return {tr("Frame %1 ms (surfaces %2, resolve %3) · every mesh opaque: no fragment lists")
                .arg(statistics.totalGpuMs, 0, 'f', 0)
                .arg(statistics.depthPassMs, 0, 'f', 0)
                .arg(statistics.resolvePassMs, 0, 'f', 0),
            false};
  }
  const QString text = tr("Frame %1 ms (depth %2, lists %3, resolve %4) · %5 fragments, ≤ %6 per "
                          "pixel · nodes %7/%8 MiB")
                           .arg(statistics.totalGpuMs, 0, 'f', 0)
                           .arg(statistics.depthPassMs, 0, 'f', 0)
                           .arg(statistics.listPassMs, 0, 'f', 0)
                           .arg(statistics.resolvePassMs, 0, 'f', 0)
                           .arg(statistics.fragments)
                           .arg(statistics.maxListLength)
                           .arg(megabytes(statistics.fragments * render::NodeBuffer::kNodeBytes))
                           .arg(megabytes(statistics.nodeBytes));
  return {text, false};
}

FrameStatusText FrameStatusText::refinement(double progress, const FrameQuality& shown) {
  const int percent = static_cast<int>(std::lround(std::clamp(progress, 0.0, 1.0) * 100.0));
  const int resolution = static_cast<int>(std::lround(shown.resolutionScale * 100.0));
  return {tr("Refining to full quality: %1 % (showing %2 % resolution, step × %3)")
              .arg(percent)
              .arg(resolution)
              .arg(shown.stepFactor, 0, 'g', 2),
          false};
}

}  // namespace diaphane::ui
