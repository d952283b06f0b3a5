#include "render/MeshLevelChoice.h"

#include <algorithm>
#include <limits>

#include "geometry/MeshLevels.h"

namespace diaphane::render {
namespace {

// The smallest distance in front of the camera over the box's corners: the depth is linear
// over the box, so its least value lies at a corner.
double nearestDepth(const Bounds& bounds, const glm::dmat4& view) {
  double nearest = std::numeric_limits<double>::infinity();
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 point{(corner & 1) != 0 ? bounds.max.x : bounds.min.x,
                           (corner & 2) != 0 ? bounds.max.y : bounds.min.y,
                           (corner & 4) != 0 ? bounds.max.z : bounds.min.z};
    nearest = std::min(nearest, -(view * glm::dvec4(point, 1.0)).z);
  }
  return nearest;
}

bool isOrthographic(const glm::dmat4& projection) { return projection[2][3] == 0.0; }

// The near plane's distance of a perspective projection (what lies nearer is clipped away).
double nearPlane(const glm::dmat4& projection) {
  return projection[3][2] / (projection[2][2] - 1.0);
}

}  // namespace

double MeshLevelChoice::pixelSizeAt(const Bounds& bounds, const glm::dmat4& view,
                                    const glm::dmat4& projection, glm::ivec2 size) {
  if (bounds.empty || size.x <= 0 || size.y <= 0) return 0.0;
  // Of the two pixel sides, the shorter.
  const double scale = std::max(projection[0][0] * size.x, projection[1][1] * size.y);
  if (!(scale > 0.0)) return 0.0;
  if (isOrthographic(projection)) return 2.0 / scale;
  const double depth = std::max(nearestDepth(bounds, view), nearPlane(projection));
  return depth > 0.0 ? 2.0 * depth / scale : 0.0;
}

std::vector<std::uint8_t> MeshLevelChoice::choose(const std::vector<SegmentRange>& segments,
                                                  const std::vector<std::size_t>& drawn,
                                                  const glm::dmat4& view,
                                                  const glm::dmat4& projection, glm::ivec2 size,
                                                  double maxPixels) {
  std::vector<std::uint8_t> levels(segments.size(), 0);
  if (!(maxPixels > 0.0)) return levels;
  std::vector<double> errors;
  for (const std::size_t segment : drawn) {
    const SegmentRange& range = segments[segment];
    if (range.levels.size() < 2) continue;
    errors.clear();
    for (std::size_t level = 1; level < range.levels.size(); ++level)
      errors.push_back(range.levels[level].errorMm);
    const double pixel = pixelSizeAt(range.bounds, view, projection, size);
    levels[segment] = static_cast<std::uint8_t>(MeshLevels::choose(errors, pixel, maxPixels));
  }
  return levels;
}

}  // namespace diaphane::render
