#include "calvaria/planning/mesh/mesh_topology.hpp"

#include <algorithm>
#include <array>
#include <numeric>
#include <unordered_map>

#include "calvaria/planning/common/union_find.hpp"
#include "calvaria/planning/mesh/half_edge_table.hpp"
#include "calvaria/planning/mesh/mesh_repair.hpp"

namespace calvaria {

EdgeTopology edgeTopology(const TriMesh& mesh) {
  EdgeTopology topology;
  const std::vector<detail::HalfEdge> edges = detail::sortedHalfEdges(mesh);
  detail::forEachEdge(edges, [&](std::size_t first, std::size_t last) {
    ++topology.edgeCount;
    const std::size_t uses = last - first;
    if (uses == 1) {
      topology.boundaryEdges.push_back({edges[first].from, edges[first].to});
    } else if (uses == 2) {
      if (edges[first].from == edges[first + 1].from) ++topology.inconsistentEdges;
    } else {
      topology.nonManifoldEdges.push_back(
          {static_cast<int>(edges[first].key >> 32), static_cast<int>(edges[first].key & 0xffffffffu)});
    }
  });
  return topology;
}

namespace {

bool isWatertight(const TriMesh& mesh, const EdgeTopology& topology) {
  return mesh.F.rows() > 0 && topology.boundaryEdges.empty() && topology.nonManifoldEdges.empty() &&
         topology.inconsistentEdges == 0;
}

// Chains boundary edges (directed as in their faces) into loops.
std::vector<std::vector<int>> chainLoops(const std::vector<Edge>& boundary) {
  std::unordered_multimap<int, std::size_t> edgesFrom;  // start vertex -> boundary edge
  edgesFrom.reserve(boundary.size());
  for (std::size_t e = 0; e < boundary.size(); ++e) edgesFrom.emplace(boundary[e][0], e);

  std::vector<bool> used(boundary.size(), false);
  std::vector<std::vector<int>> loops;
  for (std::size_t start = 0; start < boundary.size(); ++start) {
    if (used[start]) continue;
    std::vector<int> loop;
    std::size_t e = start;
    while (true) {
      used[e] = true;
      loop.push_back(boundary[e][0]);
      const int next = boundary[e][1];
      if (next == boundary[start][0]) break;
      // Prefer the lowest-numbered unused continuation so that the result does not depend on hashing.
      std::size_t chosen = boundary.size();
      auto [it, end] = edgesFrom.equal_range(next);
      for (; it != end; ++it)
        if (!used[it->second] && it->second < chosen) chosen = it->second;
      if (chosen == boundary.size()) break;  // an open chain: edges of inconsistent orientation
      e = chosen;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace

bool isWatertight(const TriMesh& mesh) { return isWatertight(mesh, edgeTopology(mesh)); }

std::vector<std::vector<int>> boundaryLoops(const TriMesh& mesh) { return chainLoops(edgeTopology(mesh).boundaryEdges); }

Components connectedComponents(const TriMesh& mesh) {
  detail::UnionFind sets(static_cast<std::size_t>(mesh.V.rows()));
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    sets.unite(mesh.F(f, 0), mesh.F(f, 1));
    sets.unite(mesh.F(f, 0), mesh.F(f, 2));
  }
  // Number the roots in order of first appearance, count faces, then renumber largest first.
  std::unordered_map<int, int> rootIndex;
  std::vector<int> raw(static_cast<std::size_t>(mesh.F.rows()));
  std::vector<std::size_t> counts;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const int root = sets.find(mesh.F(f, 0));
    auto [it, inserted] = rootIndex.emplace(root, static_cast<int>(counts.size()));
    if (inserted) counts.push_back(0);
    raw[static_cast<std::size_t>(f)] = it->second;
    ++counts[static_cast<std::size_t>(it->second)];
  }
  std::vector<int> order(counts.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return counts[a] > counts[b]; });
  std::vector<int> rank(counts.size());
  for (std::size_t i = 0; i < order.size(); ++i) rank[static_cast<std::size_t>(order[i])] = static_cast<int>(i);

  Components components;
  components.count = static_cast<int>(counts.size());
  components.faceComponent.resize(raw.size());
  for (std::size_t f = 0; f < raw.size(); ++f) components.faceComponent[f] = rank[static_cast<std::size_t>(raw[f])];
  for (int c : order) components.faceCounts.push_back(counts[static_cast<std::size_t>(c)]);
  return components;
}

MeshStatistics meshStatistics(const TriMesh& mesh) {
  MeshStatistics stats;
  const EdgeTopology topology = edgeTopology(mesh);
  stats.vertices = static_cast<std::size_t>(mesh.V.rows());
  stats.faces = static_cast<std::size_t>(mesh.F.rows());
  stats.components = connectedComponents(mesh).count;
  stats.boundaryEdges = topology.boundaryEdges.size();
  stats.boundaryLoops = chainLoops(topology.boundaryEdges).size();
  stats.nonManifoldEdges = topology.nonManifoldEdges.size();
  stats.inconsistentEdges = topology.inconsistentEdges;
  stats.degenerateFaces = degenerateFaces(mesh).size();
  stats.watertight = isWatertight(mesh, topology);
  stats.bounds = boundingBox(mesh);
  stats.area = surfaceArea(mesh);
  stats.volume = signedVolume(mesh);
  return stats;
}

std::vector<TriMesh> connectedParts(const TriMesh& mesh) {
  if (mesh.F.rows() == 0) return {};
  const Components components = connectedComponents(mesh);
  std::vector<TriMesh> parts(static_cast<std::size_t>(components.count));
  std::vector<std::vector<int>> vertexOf(parts.size(), std::vector<int>());
  std::vector<std::vector<std::array<int, 3>>> faces(parts.size());
  std::vector<std::vector<Eigen::Vector3d>> points(parts.size());
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const auto part = static_cast<std::size_t>(components.faceComponent[static_cast<std::size_t>(f)]);
    if (vertexOf[part].empty()) vertexOf[part].assign(static_cast<std::size_t>(mesh.V.rows()), -1);
    std::array<int, 3> face{};
    for (int k = 0; k < 3; ++k) {
      int& mine = vertexOf[part][static_cast<std::size_t>(mesh.F(f, k))];
      if (mine < 0) mine = static_cast<int>(points[part].size()), points[part].emplace_back(mesh.V.row(mesh.F(f, k)));
      face[static_cast<std::size_t>(k)] = mine;
    }
    faces[part].push_back(face);
  }
  for (std::size_t part = 0; part < parts.size(); ++part) {
    parts[part].V.resize(static_cast<Eigen::Index>(points[part].size()), 3);
    for (std::size_t v = 0; v < points[part].size(); ++v) parts[part].V.row(static_cast<Eigen::Index>(v)) = points[part][v];
    parts[part].F.resize(static_cast<Eigen::Index>(faces[part].size()), 3);
    for (std::size_t f = 0; f < faces[part].size(); ++f)
      for (int k = 0; k < 3; ++k) parts[part].F(static_cast<Eigen::Index>(f), k) = faces[part][f][static_cast<std::size_t>(k)];
  }
  return parts;
}

}  // namespace calvaria
