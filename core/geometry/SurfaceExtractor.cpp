#include "geometry/SurfaceExtractor.h"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "geometry/MarchingTetrahedra.h"
#include "geometry/MeshTopology.h"
#include "geometry/QuadricDecimator.h"
#include "geometry/WindowedSincSmoother.h"

namespace diaphane {

namespace {

bool matches(std::int16_t value, int label) { return label == 0 ? value != 0 : value == label; }

// The label's voxels inside `box`, with one empty voxel of padding on every side.
std::vector<std::uint8_t> paddedMask(const Volume& labels, int label, const VoxelBox& box,
                                     glm::ivec3& dims) {
  dims = box.max - box.min + glm::ivec3(3);
  const auto nx = static_cast<std::size_t>(dims.x);
  const auto ny = static_cast<std::size_t>(dims.y);
  std::vector<std::uint8_t> mask(nx * ny * static_cast<std::size_t>(dims.z), 0);
  const auto voxels = labels.voxels();
  const auto vx = static_cast<std::size_t>(labels.dimensions().x);
  const auto vy = static_cast<std::size_t>(labels.dimensions().y);
  for (int k = box.min.z; k <= box.max.z; ++k) {
    for (int j = box.min.y; j <= box.max.y; ++j) {
      const std::size_t row = vx * (static_cast<std::size_t>(j) + vy * static_cast<std::size_t>(k));
      const std::size_t out = nx * (static_cast<std::size_t>(j - box.min.y + 1) +
                                    ny * static_cast<std::size_t>(k - box.min.z + 1));
      for (int i = box.min.x; i <= box.max.x; ++i) {
        if (matches(voxels[row + static_cast<std::size_t>(i)], label)) {
          mask[out + static_cast<std::size_t>(i - box.min.x + 1)] = 1;
        }
      }
    }
  }
  return mask;
}

// Signed volume of each connected component.
std::vector<double> componentVolumes(const TriangleSurface& surface,
                                     const std::vector<std::uint32_t>& labels, std::size_t count) {
  std::vector<double> volumes(count, 0.0);
  for (std::size_t t = 0; t + 2 < surface.indices.size(); t += 3) {
    const glm::dvec3& a = surface.positions[surface.indices[t]];
    const glm::dvec3& b = surface.positions[surface.indices[t + 1]];
    const glm::dvec3& c = surface.positions[surface.indices[t + 2]];
    volumes[labels[surface.indices[t]]] += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  return volumes;
}

// Area-weighted vertex normals (unnormalised: length = twice the adjacent area share).
std::vector<glm::dvec3> areaNormals(const TriangleSurface& surface) {
  std::vector<glm::dvec3> normals(surface.positions.size(), glm::dvec3(0.0));
  for (std::size_t t = 0; t + 2 < surface.indices.size(); t += 3) {
    const glm::dvec3& a = surface.positions[surface.indices[t]];
    const glm::dvec3 n = glm::cross(surface.positions[surface.indices[t + 1]] - a,
                                    surface.positions[surface.indices[t + 2]] - a);
    for (std::size_t c = 0; c < 3; ++c) normals[surface.indices[t + c]] += n;
  }
  return normals;
}

// Smoothing a coarse voxel surface still shrinks it by a few % (more for thin structures: a
// kidney at 3 mm lost 3 %, vertebrae 7 %), because part of the shape lies above the pass band.
// Move each component along its normals by the uniform offset that gives back the enclosed
// volume of the unsmoothed surface (within 0.2 % of the voxel count for compact shapes, a few %
// below it for structures two or three voxels thin); two Newton steps suffice.
void restoreVolumes(TriangleSurface& surface, const std::vector<std::uint32_t>& labels,
                    const std::vector<double>& target) {
  for (int step = 0; step < 2; ++step) {
    const std::vector<double> volumes = componentVolumes(surface, labels, target.size());
    std::vector<double> areas(target.size(), 0.0);
    for (std::size_t t = 0; t + 2 < surface.indices.size(); t += 3) {
      const glm::dvec3& a = surface.positions[surface.indices[t]];
      areas[labels[surface.indices[t]]] +=
          0.5 * glm::length(glm::cross(surface.positions[surface.indices[t + 1]] - a,
                                       surface.positions[surface.indices[t + 2]] - a));
    }
    const std::vector<glm::dvec3> normals = areaNormals(surface);
    for (std::size_t v = 0; v < surface.positions.size(); ++v) {
      const std::uint32_t c = labels[v];
      const double length = glm::length(normals[v]);
      if (areas[c] <= 0.0 || length <= 0.0) continue;
      surface.positions[v] += (target[c] - volumes[c]) / areas[c] * normals[v] / length;
    }
  }
}

// A low-pass filter shrinks a component much smaller than its pass band (a few voxels) towards
// a point, and may turn it inside out. Such islands keep their unsmoothed shape instead, so every
// component stays outward oriented and visible; the others get their volume back.
void smoothKeepingSmallComponents(TriangleSurface& surface, const SurfaceOptions& options) {
  if (options.smoothingIterations <= 0) return;
  const TriangleSurface raw = surface;
  WindowedSincSmoother::smooth(surface, {options.smoothingIterations, options.smoothingPassBand});
  const std::vector<std::uint32_t> labels =
      MeshTopology::componentLabels(raw.indices, raw.positions.size());
  const std::size_t count =
      labels.empty() ? 0 : *std::max_element(labels.begin(), labels.end()) + 1U;
  const std::vector<double> before = componentVolumes(raw, labels, count);
  const std::vector<double> after = componentVolumes(surface, labels, count);
  for (std::size_t v = 0; v < surface.positions.size(); ++v) {
    const std::uint32_t component = labels[v];
    if (after[component] < 0.5 * before[component]) surface.positions[v] = raw.positions[v];
  }
  restoreVolumes(surface, labels, before);
}

}  // namespace

VoxelBox SurfaceExtractor::labelBox(const Volume& labels, int label) {
  VoxelBox box;
  const glm::ivec3 d = labels.dimensions();
  const auto voxels = labels.voxels();
  std::size_t index = 0;
  for (int k = 0; k < d.z; ++k) {
    for (int j = 0; j < d.y; ++j) {
      for (int i = 0; i < d.x; ++i, ++index) {
        if (matches(voxels[index], label)) box.extend({i, j, k});
      }
    }
  }
  return box;
}

Mesh SurfaceExtractor::extract(const Volume& labels, int label, const SurfaceOptions& options) {
  return extract(labels, label, labelBox(labels, label), options);
}

Mesh SurfaceExtractor::extract(const Volume& labels, int label, const VoxelBox& box,
                               const SurfaceOptions& options) {
  if (box.empty()) return {};
  glm::ivec3 dims{0};
  const std::vector<std::uint8_t> mask = paddedMask(labels, label, box, dims);
  // Mask index m is volume index m + box.min - 1.
  TriangleSurface surface =
      MarchingTetrahedra::extract(mask, dims, glm::dvec3(box.min - glm::ivec3(1)));
  // Smooth and decimate in millimetres, so anisotropic voxels are treated by their true shape.
  surface.transform(labels.indexToPatient());
  smoothKeepingSmallComponents(surface, options);
  QuadricDecimator::decimate(surface, {options.decimateTargetReduction});
  return surface.toMesh();
}

}  // namespace diaphane
