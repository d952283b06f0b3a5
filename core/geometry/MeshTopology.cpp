#include "geometry/MeshTopology.h"

#include <algorithm>
#include <numeric>
#include <vector>

namespace diaphane {

namespace {

std::uint64_t directedKey(std::uint32_t from, std::uint32_t to) {
  return (static_cast<std::uint64_t>(from) << 32U) | to;
}

// Counts, for one undirected edge, how many triangles use it in each direction.
void classifyEdge(std::size_t forward, std::size_t backward, TopologyReport& report) {
  ++report.edges;
  const std::size_t uses = forward + backward;
  if (uses == 1) ++report.boundaryEdges;
  if (uses > 2) ++report.nonManifoldEdges;
  if (uses == 2 && forward != 1) ++report.misorientedEdges;
}

}  // namespace

TopologyReport MeshTopology::analyse(std::span<const std::uint32_t> indices) {
  TopologyReport report;
  // Each directed edge keyed by its undirected (low, high) pair plus a direction bit, sorted so
  // that both directions of one edge lie next to each other.
  std::vector<std::pair<std::uint64_t, bool>> edges;
  edges.reserve(indices.size());
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const std::uint32_t v[3] = {indices[t], indices[t + 1], indices[t + 2]};
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) {
      ++report.degenerateTriangles;
      continue;
    }
    for (std::size_t e = 0; e < 3; ++e) {
      const std::uint32_t a = v[e];
      const std::uint32_t b = v[(e + 1) % 3];
      edges.emplace_back(directedKey(std::min(a, b), std::max(a, b)), a < b);
    }
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    std::size_t forward = 0;
    while (j < edges.size() && edges[j].first == edges[i].first) {
      forward += edges[j].second ? 1U : 0U;
      ++j;
    }
    classifyEdge(forward, (j - i) - forward, report);
    i = j;
  }
  return report;
}

namespace {

std::uint32_t findRoot(std::vector<std::uint32_t>& parent, std::uint32_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

std::vector<std::uint32_t> unionFind(std::span<const std::uint32_t> indices,
                                     std::size_t vertexCount) {
  std::vector<std::uint32_t> parent(vertexCount);
  std::iota(parent.begin(), parent.end(), 0U);
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    parent[findRoot(parent, indices[t])] = findRoot(parent, indices[t + 1]);
    parent[findRoot(parent, indices[t + 1])] = findRoot(parent, indices[t + 2]);
  }
  for (std::uint32_t v = 0; v < vertexCount; ++v) parent[v] = findRoot(parent, v);
  return parent;
}

}  // namespace

std::size_t MeshTopology::componentCount(std::span<const std::uint32_t> indices,
                                         std::size_t vertexCount) {
  const std::vector<std::uint32_t> roots = unionFind(indices, vertexCount);
  std::vector<bool> used(vertexCount, false);
  for (const std::uint32_t v : indices) used[v] = true;
  std::size_t count = 0;
  for (std::uint32_t v = 0; v < vertexCount; ++v) count += (used[v] && roots[v] == v) ? 1U : 0U;
  return count;
}

std::vector<std::uint32_t> MeshTopology::componentLabels(std::span<const std::uint32_t> indices,
                                                         std::size_t vertexCount) {
  std::vector<std::uint32_t> labels = unionFind(indices, vertexCount);
  std::vector<std::uint32_t> numbering(vertexCount, UINT32_MAX);
  std::uint32_t next = 0;
  for (auto& label : labels) {
    if (numbering[label] == UINT32_MAX) numbering[label] = next++;
    label = numbering[label];
  }
  return labels;
}

}  // namespace diaphane
