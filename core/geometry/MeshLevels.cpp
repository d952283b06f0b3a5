#include "geometry/MeshLevels.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include "geometry/MeshTopology.h"
#include "geometry/QuadricDecimator.h"
#include "geometry/SurfaceDistance.h"
#include "geometry/TriangleSurface.h"

namespace diaphane {
namespace {

TriangleSurface surfaceOf(const Mesh& mesh) {
  TriangleSurface surface;
  surface.positions.reserve(mesh.positions.size());
  for (const glm::vec3& position : mesh.positions) surface.positions.emplace_back(position);
  surface.indices = mesh.indices;
  return surface;
}

}  // namespace

std::vector<MeshLevel> MeshLevels::build(const Mesh& full) {
  std::vector<MeshLevel> levels;
  if (full.triangleCount() < 4 * kFewestTriangles) return levels;
  const TopologyReport topology = MeshTopology::analyse(full);
  if (!topology.watertight() || !topology.consistentlyOriented()) return levels;
  TriangleSurface surface = surfaceOf(full);
  const SurfaceDistance toFull(full);
  for (int made = 0; made < kMostLevels; ++made) {
    const std::size_t before = surface.triangleCount();
    if (before < 4 * kFewestTriangles) break;
    QuadricDecimator::decimate(surface, {1.0 - kTrianglesKept});
    // A surface that would not thin (every collapse refused) gives no new level.
    if (surface.triangleCount() > static_cast<std::size_t>(0.75 * static_cast<double>(before)))
      break;
    auto level = std::make_shared<const Mesh>(surface.toMesh());
    // Measured against the full mesh, not summed from the decimation's estimates: those bound
    // the distance to each plane a vertex stands for, and added level by level they came to
    // several times the surface's real move.
    const double error = SurfaceDistance::between(full, toFull, *level, SurfaceDistance(*level));
    levels.push_back({std::move(level), error});
  }
  return levels;
}

void MeshLevels::buildFor(Case& shown, unsigned threads) {
  std::atomic<std::size_t> next{0};
  const std::size_t count = shown.segments.size();
  const auto work = [&] {
    for (std::size_t i = next++; i < count; i = next++) {
      Segment& segment = shown.segments[i];
      if (segment.mesh) segment.levels = build(*segment.mesh);
    }
  };
  const auto helpers = std::min<std::size_t>(std::max(threads, 1U), count);
  std::vector<std::thread> running;
  for (std::size_t t = 1; t < helpers; ++t) running.emplace_back(work);
  work();
  for (std::thread& helper : running) helper.join();
}

std::size_t MeshLevels::choose(std::span<const double> errorsMm, double pixelSizeMm,
                               double maxPixels) {
  if (!(maxPixels > 0.0) || !(pixelSizeMm > 0.0)) return 0;
  std::size_t chosen = 0;
  for (std::size_t i = 0; i < errorsMm.size(); ++i) {
    if (errorsMm[i] <= maxPixels * pixelSizeMm) chosen = i + 1;
  }
  return chosen;
}

}  // namespace diaphane
