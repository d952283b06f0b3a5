#include "geometry/QuadricDecimator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <queue>
#include <vector>

namespace diaphane {

namespace {

// Sum of squared distances to a set of planes: x^T A x + 2 b.x + c.
struct Quadric {
  glm::dmat3 a{0.0};
  glm::dvec3 b{0.0};
  double c = 0.0;

  void addPlane(const glm::dvec3& normal, double offset, double weight) {
    a += weight * glm::outerProduct(normal, normal);
    b += weight * offset * normal;
    c += weight * offset * offset;
  }
  Quadric& operator+=(const Quadric& other) {
    a += other.a;
    b += other.b;
    c += other.c;
    return *this;
  }
  [[nodiscard]] double error(const glm::dvec3& x) const {
    return glm::dot(x, a * x) + 2.0 * glm::dot(b, x) + c;
  }
};

struct Candidate {
  double cost = 0.0;
  std::uint32_t keep = 0;
  std::uint32_t remove = 0;
  std::uint32_t keepVersion = 0;
  std::uint32_t removeVersion = 0;
  glm::dvec3 position{0.0};
  bool operator>(const Candidate& other) const { return cost > other.cost; }
};

using Triangle = std::array<std::uint32_t, 3>;

class Decimator {
 public:
  explicit Decimator(TriangleSurface& surface) : surface_(surface) {
    const std::size_t vertexCount = surface.positions.size();
    for (std::size_t t = 0; t + 2 < surface.indices.size(); t += 3) {
      triangles_.push_back({surface.indices[t], surface.indices[t + 1], surface.indices[t + 2]});
    }
    alive_.assign(triangles_.size(), true);
    aliveCount_ = triangles_.size();
    vertexTriangles_.resize(vertexCount);
    quadrics_.resize(vertexCount);
    versions_.assign(vertexCount, 0);
    removed_.assign(vertexCount, false);
    for (std::uint32_t t = 0; t < triangles_.size(); ++t) {
      for (const std::uint32_t v : triangles_[t]) vertexTriangles_[v].push_back(t);
      addTriangleQuadric(t);
    }
  }

  void run(const DecimationParameters& parameters) {
    const auto target = static_cast<std::size_t>(
        std::llround(static_cast<double>(triangles_.size()) * (1.0 - parameters.targetReduction)));
    for (const Triangle& tri : triangles_) {
      for (std::size_t e = 0; e < 3; ++e) {
        const std::uint32_t a = tri[e];
        const std::uint32_t b = tri[(e + 1) % 3];
        if (a < b) push(a, b);  // a closed mesh has each edge once with a < b
      }
    }
    while (aliveCount_ > target && !queue_.empty()) {
      const Candidate candidate = queue_.top();
      queue_.pop();
      if (candidate.cost > parameters.maxError) break;
      if (!current(candidate)) continue;
      collapse(candidate);
    }
    compact();
  }

 private:
  void addTriangleQuadric(std::uint32_t t) {
    const Triangle& tri = triangles_[t];
    const glm::dvec3& p0 = surface_.positions[tri[0]];
    const glm::dvec3 cross =
        glm::cross(surface_.positions[tri[1]] - p0, surface_.positions[tri[2]] - p0);
    const double length = glm::length(cross);
    if (length <= 0.0) return;
    const glm::dvec3 normal = cross / length;
    Quadric q;
    q.addPlane(normal, -glm::dot(normal, p0), 0.5 * length);  // weighted by area
    for (const std::uint32_t v : tri) quadrics_[v] += q;
  }

  // Optimal position when the quadric is well conditioned, else the best of the ends and middle.
  void push(std::uint32_t keep, std::uint32_t remove) {
    Quadric q = quadrics_[keep];
    q += quadrics_[remove];
    const glm::dvec3& p = surface_.positions[keep];
    const glm::dvec3& r = surface_.positions[remove];
    Candidate candidate{0.0, keep, remove, versions_[keep], versions_[remove], 0.5 * (p + r)};
    candidate.cost = q.error(candidate.position);
    const double det = glm::determinant(q.a);
    const double scale = glm::length(q.a[0]) + glm::length(q.a[1]) + glm::length(q.a[2]);
    if (std::abs(det) > 1e-9 * scale * scale * scale) {
      const glm::dvec3 optimum = -(glm::inverse(q.a) * q.b);
      // Far-away optima come from nearly flat quadrics; stay near the edge instead.
      if (glm::length(optimum - candidate.position) < glm::length(p - r)) {
        const double cost = q.error(optimum);
        if (cost < candidate.cost) {
          candidate.cost = cost;
          candidate.position = optimum;
        }
      }
    }
    for (const glm::dvec3& end : {p, r}) {
      const double cost = q.error(end);
      if (cost < candidate.cost) {
        candidate.cost = cost;
        candidate.position = end;
      }
    }
    candidate.cost = std::max(candidate.cost, 0.0);
    queue_.push(candidate);
  }

  [[nodiscard]] bool current(const Candidate& c) const {
    return !removed_[c.keep] && !removed_[c.remove] && versions_[c.keep] == c.keepVersion &&
           versions_[c.remove] == c.removeVersion;
  }

  [[nodiscard]] std::vector<std::uint32_t> neighbours(std::uint32_t v) const {
    std::vector<std::uint32_t> result;
    for (const std::uint32_t t : vertexTriangles_[v]) {
      if (!alive_[t]) continue;
      for (const std::uint32_t w : triangles_[t]) {
        if (w != v) result.push_back(w);
      }
    }
    std::sort(result.begin(), result.end());
    result.erase(std::unique(result.begin(), result.end()), result.end());
    return result;
  }

  // Link condition: the edge's end points share exactly its two opposite vertices, and the merged
  // vertex keeps at least three neighbours (no collapse of a tetrahedron into a sheet).
  [[nodiscard]] bool keepsManifold(std::uint32_t keep, std::uint32_t remove) const {
    const auto a = neighbours(keep);
    const auto b = neighbours(remove);
    std::vector<std::uint32_t> common;
    std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
    const std::size_t unionSize = a.size() + b.size() - common.size();
    return common.size() == 2 && unionSize >= 5;  // union includes keep and remove themselves
  }

  // Refuses to turn any surviving triangle over or make it (nearly) degenerate.
  [[nodiscard]] bool keepsOrientation(std::uint32_t keep, std::uint32_t remove,
                                      const glm::dvec3& target) const {
    for (const std::uint32_t v : {keep, remove}) {
      for (const std::uint32_t t : vertexTriangles_[v]) {
        if (!alive_[t]) continue;
        const Triangle& tri = triangles_[t];
        const bool hasKeep = std::find(tri.begin(), tri.end(), keep) != tri.end();
        const bool hasRemove = std::find(tri.begin(), tri.end(), remove) != tri.end();
        if (hasKeep && hasRemove) continue;  // dies with the edge
        std::array<glm::dvec3, 3> before{};
        std::array<glm::dvec3, 3> after{};
        for (std::size_t c = 0; c < 3; ++c) {
          before[c] = surface_.positions[tri[c]];
          after[c] = tri[c] == v ? target : before[c];
        }
        const glm::dvec3 n0 = glm::cross(before[1] - before[0], before[2] - before[0]);
        const glm::dvec3 n1 = glm::cross(after[1] - after[0], after[2] - after[0]);
        const double l0 = glm::length(n0);
        const double l1 = glm::length(n1);
        if (l1 <= 1e-12 * (l0 + 1e-300) || glm::dot(n0, n1) < 0.2 * l0 * l1) return false;
      }
    }
    return true;
  }

  void collapse(const Candidate& c) {
    if (!keepsManifold(c.keep, c.remove) || !keepsOrientation(c.keep, c.remove, c.position)) return;
    for (const std::uint32_t t : vertexTriangles_[c.remove]) {
      if (!alive_[t]) continue;
      Triangle& tri = triangles_[t];
      if (std::find(tri.begin(), tri.end(), c.keep) != tri.end()) {
        alive_[t] = false;
        --aliveCount_;
        continue;
      }
      std::replace(tri.begin(), tri.end(), c.remove, c.keep);
      vertexTriangles_[c.keep].push_back(t);
    }
    auto& keepList = vertexTriangles_[c.keep];
    keepList.erase(std::remove_if(keepList.begin(), keepList.end(),
                                  [this](std::uint32_t t) { return !alive_[t]; }),
                   keepList.end());
    vertexTriangles_[c.remove].clear();
    surface_.positions[c.keep] = c.position;
    quadrics_[c.keep] += quadrics_[c.remove];
    removed_[c.remove] = true;
    ++versions_[c.keep];
    ++versions_[c.remove];
    for (const std::uint32_t w : neighbours(c.keep)) push(c.keep, w);
  }

  void compact() {
    std::vector<std::uint32_t> remap(surface_.positions.size(), UINT32_MAX);
    std::vector<glm::dvec3> positions;
    std::vector<std::uint32_t> indices;
    indices.reserve(aliveCount_ * 3);
    for (std::size_t t = 0; t < triangles_.size(); ++t) {
      if (!alive_[t]) continue;
      for (const std::uint32_t v : triangles_[t]) {
        if (remap[v] == UINT32_MAX) {
          remap[v] = static_cast<std::uint32_t>(positions.size());
          positions.push_back(surface_.positions[v]);
        }
        indices.push_back(remap[v]);
      }
    }
    surface_.positions = std::move(positions);
    surface_.indices = std::move(indices);
  }

  TriangleSurface& surface_;
  std::vector<Triangle> triangles_;
  std::vector<bool> alive_;
  std::size_t aliveCount_ = 0;
  std::vector<std::vector<std::uint32_t>> vertexTriangles_;
  std::vector<Quadric> quadrics_;
  std::vector<std::uint32_t> versions_;
  std::vector<bool> removed_;
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<>> queue_;
};

}  // namespace

void QuadricDecimator::decimate(TriangleSurface& surface, const DecimationParameters& parameters) {
  if (parameters.targetReduction <= 0.0 || surface.indices.size() < 12) return;
  Decimator decimator(surface);
  decimator.run(parameters);
}

}  // namespace diaphane
