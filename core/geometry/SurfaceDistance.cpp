#include "geometry/SurfaceDistance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace diaphane {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// A grid of at most this many cells, whatever the surface's extent, listing the triangles at most
// this many times each on average (beyond the cells' own count).
constexpr double kMostCells = 1.0e6;
constexpr double kMostEntriesPerTriangle = 32.0;

// The squared distance from p to the nearest point of triangle abc (Ericson, Real-Time
// Collision Detection, 5.1.5: the Voronoi regions of the vertices, edges and face).
double squaredDistance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                       const glm::dvec3& c) {
  const glm::dvec3 ab = b - a;
  const glm::dvec3 ac = c - a;
  const glm::dvec3 ap = p - a;
  const double d1 = glm::dot(ab, ap);
  const double d2 = glm::dot(ac, ap);
  const auto squared = [&p](const glm::dvec3& q) { return glm::dot(p - q, p - q); };
  if (d1 <= 0.0 && d2 <= 0.0) return squared(a);
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp);
  const double d4 = glm::dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return squared(b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return squared(a + ab * (d1 / (d1 - d3)));
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp);
  const double d6 = glm::dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return squared(c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return squared(a + ac * (d2 / (d2 - d6)));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
    return squared(b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))));
  const double denominator = va + vb + vc;
  if (!(std::abs(denominator) > 0.0)) {
    // A degenerate triangle: its nearest point lies on one of its edges, all checked above
    // except for the case of a segment, whose ends are the vertices.
    return std::min({squared(a), squared(b), squared(c)});
  }
  return squared(a + ab * (vb / denominator) + ac * (vc / denominator));
}

double surfaceArea(const std::vector<glm::dvec3>& corners) {
  double area = 0.0;
  for (std::size_t i = 0; i + 2 < corners.size(); i += 3) {
    area += 0.5 * glm::length(glm::cross(corners[i + 1] - corners[i], corners[i + 2] - corners[i]));
  }
  return area;
}

}  // namespace

SurfaceDistance::SurfaceDistance(const Mesh& surface) {
  std::vector<glm::dvec3> corners;
  corners.reserve(surface.indices.size());
  Bounds bounds;
  for (const std::uint32_t index : surface.indices) {
    // Not a mesh to measure (a bad index, a coordinate that is not finite): no triangles.
    if (index >= surface.positions.size()) return;
    const glm::dvec3 corner(surface.positions[index]);
    if (!std::isfinite(corner.x) || !std::isfinite(corner.y) || !std::isfinite(corner.z)) return;
    corners.push_back(corner);
    bounds.extend(corners.back());
  }
  const std::size_t count = corners.size() / 3;
  if (count == 0) return;
  triangles_.reserve(count);
  for (std::size_t t = 0; t < count; ++t)
    triangles_.push_back({corners[3 * t], corners[3 * t + 1], corners[3 * t + 2]});

  // Cells about twice a typical triangle's size, then coarser while there would be too many
  // (a sparse or flat surface across a wide box) or while the triangles would be listed in too
  // many (large triangles among small ones).
  cellSize_ = std::max(2.0 * std::sqrt(surfaceArea(corners) / static_cast<double>(count)), 1e-6);
  placeGrid(bounds);
  while (cellCount() > kMostCells) enlargeCells(bounds, 1.25);
  const double mostEntries = kMostEntriesPerTriangle * static_cast<double>(count) + kMostCells;
  while (static_cast<double>(listedEntries()) > mostEntries) enlargeCells(bounds, 1.5);
  fillCells();
}

void SurfaceDistance::placeGrid(const Bounds& bounds) {
  origin_ = bounds.min - glm::dvec3(cellSize_);  // one cell of padding on every side
  cells_ = glm::ivec3(glm::floor((bounds.max - bounds.min) / cellSize_)) + 3;
}

void SurfaceDistance::enlargeCells(const Bounds& bounds, double factor) {
  cellSize_ *= factor;
  placeGrid(bounds);
}

double SurfaceDistance::cellCount() const {
  return static_cast<double>(cells_.x) * static_cast<double>(cells_.y) *
         static_cast<double>(cells_.z);
}

// The first and last cells, per axis, that a triangle's box overlaps.
std::pair<glm::ivec3, glm::ivec3> SurfaceDistance::cellRangeOf(const Triangle& triangle) const {
  return {cellOf(glm::min(triangle.a, glm::min(triangle.b, triangle.c))),
          cellOf(glm::max(triangle.a, glm::max(triangle.b, triangle.c)))};
}

// Every cell a triangle's box overlaps lists it.
template <typename Visit>
void SurfaceDistance::forEachCellOf(const Triangle& triangle, const Visit& visit) const {
  const auto [low, high] = cellRangeOf(triangle);
  for (int z = low.z; z <= high.z; ++z)
    for (int y = low.y; y <= high.y; ++y)
      for (int x = low.x; x <= high.x; ++x) visit(cellIndex({x, y, z}));
}

std::uint64_t SurfaceDistance::listedEntries() const {
  std::uint64_t entries = 0;
  for (const Triangle& triangle : triangles_) {
    const auto [low, high] = cellRangeOf(triangle);
    const glm::ivec3 span = high - low + 1;
    entries += static_cast<std::uint64_t>(span.x) * static_cast<std::uint64_t>(span.y) *
               static_cast<std::uint64_t>(span.z);
  }
  return entries;
}

void SurfaceDistance::fillCells() {
  cellStart_.assign(cellIndex(cells_ - 1) + 2, 0);
  for (const Triangle& triangle : triangles_)
    forEachCellOf(triangle, [this](std::size_t cell) { ++cellStart_[cell + 1]; });
  for (std::size_t i = 1; i < cellStart_.size(); ++i) cellStart_[i] += cellStart_[i - 1];
  cellTriangles_.resize(cellStart_.back());
  std::vector<std::uint32_t> filled(cellStart_.begin(), cellStart_.end() - 1);
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    forEachCellOf(triangles_[t], [&](std::size_t cell) {
      cellTriangles_[filled[cell]++] = static_cast<std::uint32_t>(t);
    });
  }
}

glm::ivec3 SurfaceDistance::cellOf(const glm::dvec3& point) const {
  const glm::dvec3 scaled = glm::floor((point - origin_) / cellSize_);
  return glm::clamp(glm::ivec3(glm::clamp(scaled, glm::dvec3(-1.0), glm::dvec3(cells_))),
                    glm::ivec3(0), cells_ - 1);
}

std::size_t SurfaceDistance::cellIndex(const glm::ivec3& cell) const {
  return (static_cast<std::size_t>(cell.z) * static_cast<std::size_t>(cells_.y) +
          static_cast<std::size_t>(cell.y)) *
             static_cast<std::size_t>(cells_.x) +
         static_cast<std::size_t>(cell.x);
}

void SurfaceDistance::searchShell(const glm::dvec3& point, const glm::ivec3& centre, int ring,
                                  double enough, double& nearest) const {
  const glm::ivec3 low = glm::max(centre - ring, glm::ivec3(0));
  const glm::ivec3 high = glm::min(centre + ring, cells_ - 1);
  const double enoughSquared = enough * enough;
  double nearestSquared = nearest * nearest;
  for (int z = low.z; z <= high.z; ++z) {
    for (int y = low.y; y <= high.y; ++y) {
      for (int x = low.x; x <= high.x; ++x) {
        const glm::ivec3 offset = glm::abs(glm::ivec3(x, y, z) - centre);
        if (std::max({offset.x, offset.y, offset.z}) != ring) continue;  // an inner shell's
        const std::size_t cell = cellIndex({x, y, z});
        for (std::uint32_t i = cellStart_[cell]; i < cellStart_[cell + 1]; ++i) {
          const Triangle& triangle = triangles_[cellTriangles_[i]];
          nearestSquared =
              std::min(nearestSquared, squaredDistance(point, triangle.a, triangle.b, triangle.c));
          if (nearestSquared <= enoughSquared) {
            nearest = std::sqrt(nearestSquared);
            return;
          }
        }
      }
    }
  }
  nearest = std::sqrt(nearestSquared);
}

double SurfaceDistance::distanceBeyond(const glm::dvec3& point, const glm::ivec3& centre,
                                       int ring) const {
  double beyond = kInfinity;
  for (int axis = 0; axis < 3; ++axis) {
    if (centre[axis] - ring > 0) {
      const double face = origin_[axis] + (centre[axis] - ring) * cellSize_;
      beyond = std::min(beyond, std::max(point[axis] - face, 0.0));
    }
    if (centre[axis] + ring < cells_[axis] - 1) {
      const double face = origin_[axis] + (centre[axis] + ring + 1) * cellSize_;
      beyond = std::min(beyond, std::max(face - point[axis], 0.0));
    }
  }
  return beyond;
}

double SurfaceDistance::to(const glm::dvec3& point, double enough) const {
  if (triangles_.empty()) return kInfinity;
  if (!std::isfinite(point.x) || !std::isfinite(point.y) || !std::isfinite(point.z))
    return kInfinity;
  const glm::ivec3 centre = cellOf(point);
  const int rings = std::max({cells_.x, cells_.y, cells_.z});
  double nearest = kInfinity;
  for (int ring = 0; ring < rings; ++ring) {
    searchShell(point, centre, ring, enough, nearest);
    if (nearest <= enough || nearest <= distanceBeyond(point, centre, ring)) break;
  }
  return nearest;
}

double SurfaceDistance::between(const Mesh& a, const Mesh& b) {
  return between(a, SurfaceDistance(a), b, SurfaceDistance(b));
}

double SurfaceDistance::between(const Mesh& a, const SurfaceDistance& toA, const Mesh& b,
                                const SurfaceDistance& toB) {
  double largest = 0.0;
  // Each point only needs searching until it is known not to raise the largest so far.
  for (const glm::vec3& p : a.positions) largest = std::max(largest, toB.to(p, largest));
  for (const glm::vec3& p : b.positions) largest = std::max(largest, toA.to(p, largest));
  const bool aCoarser = a.triangleCount() < b.triangleCount();
  const SurfaceDistance& other = aCoarser ? toB : toA;
  for (const Triangle& t : (aCoarser ? toA : toB).triangles_) {
    for (const glm::dvec3& sample :
         {(t.a + t.b) * 0.5, (t.b + t.c) * 0.5, (t.c + t.a) * 0.5, (t.a + t.b + t.c) / 3.0}) {
      largest = std::max(largest, other.to(sample, largest));
    }
  }
  return largest;
}

}  // namespace diaphane
