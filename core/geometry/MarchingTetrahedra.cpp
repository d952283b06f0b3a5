#include "geometry/MarchingTetrahedra.h"

#include <array>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace diaphane {

namespace {

constexpr std::uint32_t kNoVertex = std::numeric_limits<std::uint32_t>::max();

// Cube corners are numbered by bits: bit 0 = +x, bit 1 = +y, bit 2 = +z. Each Kuhn tetrahedron is
// a monotone path 0 -> 7 adding one axis at a time, so any two of its corners are ordered by bit
// inclusion and every tetrahedron edge is "lower corner + direction bits". All cubes use the same
// split, so shared faces are split the same way on both sides.
constexpr std::array<std::array<int, 4>, 6> kTetrahedra = {{
    {0, 1, 3, 7},
    {0, 1, 5, 7},
    {0, 2, 3, 7},
    {0, 2, 6, 7},
    {0, 4, 5, 7},
    {0, 4, 6, 7},
}};

glm::ivec3 cornerOffset(int corner) { return {corner & 1, (corner >> 1) & 1, (corner >> 2) & 1}; }

// Vertices live on grid edges identified by their lower grid point and direction (1..7). Only
// two z layers of lower points are alive at a time, which bounds memory for large boxes.
class EdgeVertexCache {
 public:
  EdgeVertexCache(glm::ivec3 dims, glm::dvec3 origin, TriangleSurface& surface)
      : dims_(dims),
        origin_(origin),
        surface_(surface),
        layerSize_(static_cast<std::size_t>(dims.x) * static_cast<std::size_t>(dims.y) * 7U),
        layers_{std::vector<std::uint32_t>(layerSize_, kNoVertex),
                std::vector<std::uint32_t>(layerSize_, kNoVertex)} {}

  // Cells of z layer k use lower points in layers k and k + 1.
  void advanceTo(int k) {
    if (k == currentZ_) return;
    std::swap(layers_[0], layers_[1]);
    std::fill(layers_[1].begin(), layers_[1].end(), kNoVertex);
    currentZ_ = k;
  }

  std::uint32_t vertex(glm::ivec3 lower, int direction) {
    auto& layer = layers_[static_cast<std::size_t>(lower.z - currentZ_)];
    const std::size_t slot =
        (static_cast<std::size_t>(lower.x) +
         static_cast<std::size_t>(dims_.x) * static_cast<std::size_t>(lower.y)) *
            7U +
        static_cast<std::size_t>(direction - 1);
    if (layer[slot] == kNoVertex) {
      layer[slot] = static_cast<std::uint32_t>(surface_.positions.size());
      surface_.positions.push_back(origin_ + glm::dvec3(lower) +
                                   0.5 * glm::dvec3(cornerOffset(direction)));
    }
    return layer[slot];
  }

 private:
  glm::ivec3 dims_;
  glm::dvec3 origin_;
  TriangleSurface& surface_;
  std::size_t layerSize_;
  std::array<std::vector<std::uint32_t>, 2> layers_;
  int currentZ_ = 0;
};

struct CellCorners {
  glm::ivec3 base{0};
  std::array<bool, 8> inside{};
};

// Emits a triangle facing from the inside corners towards the outside ones. Within one
// tetrahedron the level set is planar and normal to the (constant) gradient, so this test is exact.
void emitOriented(TriangleSurface& surface, std::array<std::uint32_t, 3> v,
                  const glm::dvec3& outward) {
  const glm::dvec3& a = surface.positions[v[0]];
  const glm::dvec3 n = glm::cross(surface.positions[v[1]] - a, surface.positions[v[2]] - a);
  if (glm::dot(n, outward) < 0.0) std::swap(v[1], v[2]);
  surface.indices.insert(surface.indices.end(), v.begin(), v.end());
}

void polygoniseTetrahedron(const CellCorners& cell, const std::array<int, 4>& tet,
                           EdgeVertexCache& cache, TriangleSurface& surface) {
  std::array<int, 4> in{};
  std::array<int, 4> out{};
  std::size_t inCount = 0;
  std::size_t outCount = 0;
  for (int corner : tet) {
    if (cell.inside[static_cast<std::size_t>(corner)])
      in[inCount++] = corner;
    else
      out[outCount++] = corner;
  }
  if (inCount == 0 || outCount == 0) return;
  auto edgeVertex = [&](int p, int q) {
    const int lower = (p & q) == p ? p : q;  // corners of a Kuhn tetrahedron nest by bits
    return cache.vertex(cell.base + cornerOffset(lower), p ^ q);
  };
  glm::dvec3 outward(0.0);
  for (std::size_t i = 0; i < outCount; ++i)
    outward += glm::dvec3(cornerOffset(out[i])) / double(outCount);
  for (std::size_t i = 0; i < inCount; ++i)
    outward -= glm::dvec3(cornerOffset(in[i])) / double(inCount);

  if (inCount == 1 || outCount == 1) {
    const bool single = inCount == 1;
    const int apex = single ? in[0] : out[0];
    const auto& others = single ? out : in;
    emitOriented(
        surface,
        {edgeVertex(apex, others[0]), edgeVertex(apex, others[1]), edgeVertex(apex, others[2])},
        outward);
    return;
  }
  // Two in, two out: a planar quad a-c, a-d, b-d, b-c, split along one diagonal.
  const std::uint32_t ac = edgeVertex(in[0], out[0]);
  const std::uint32_t ad = edgeVertex(in[0], out[1]);
  const std::uint32_t bd = edgeVertex(in[1], out[1]);
  const std::uint32_t bc = edgeVertex(in[1], out[0]);
  emitOriented(surface, {ac, ad, bd}, outward);
  emitOriented(surface, {ac, bd, bc}, outward);
}

}  // namespace

TriangleSurface MarchingTetrahedra::extract(std::span<const std::uint8_t> mask, glm::ivec3 dims,
                                            glm::dvec3 origin) {
  const std::size_t nx = static_cast<std::size_t>(dims.x);
  const std::size_t ny = static_cast<std::size_t>(dims.y);
  if (dims.x < 2 || dims.y < 2 || dims.z < 2 ||
      mask.size() != nx * ny * static_cast<std::size_t>(dims.z)) {
    throw std::invalid_argument("MarchingTetrahedra: mask size does not match dimensions");
  }
  TriangleSurface surface;
  EdgeVertexCache cache(dims, origin, surface);
  auto at = [&](int x, int y, int z) {
    return mask[static_cast<std::size_t>(x) +
                nx * (static_cast<std::size_t>(y) + ny * static_cast<std::size_t>(z))] != 0;
  };
  CellCorners cell;
  for (int z = 0; z + 1 < dims.z; ++z) {
    cache.advanceTo(z);
    for (int y = 0; y + 1 < dims.y; ++y) {
      for (int x = 0; x + 1 < dims.x; ++x) {
        int count = 0;
        for (int c = 0; c < 8; ++c) {
          const glm::ivec3 o = cornerOffset(c);
          const bool inside = at(x + o.x, y + o.y, z + o.z);
          cell.inside[static_cast<std::size_t>(c)] = inside;
          count += inside ? 1 : 0;
        }
        if (count == 0 || count == 8) continue;
        cell.base = {x, y, z};
        for (const auto& tet : kTetrahedra) polygoniseTetrahedron(cell, tet, cache, surface);
      }
    }
  }
  return surface;
}

}  // namespace diaphane
