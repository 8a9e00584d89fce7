#pragma once
// Internal: the directed edges of a mesh sorted by their undirected key, so that the faces sharing an
// edge are neighbours in one array. Used by topology, orientation and repair.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria::detail {

struct HalfEdge {
  std::uint64_t key;  // (low vertex << 32) | high vertex
  int face;
  int from;  // the edge runs from `from` to the other vertex of the key, inside `face`
  int to;
};

inline std::uint64_t undirectedKey(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return (lo << 32) | hi;
}

inline std::vector<HalfEdge> sortedHalfEdges(const TriMesh& mesh) {
  std::vector<HalfEdge> edges;
  edges.reserve(static_cast<std::size_t>(mesh.F.rows()) * 3);
  for (int f = 0; f < static_cast<int>(mesh.F.rows()); ++f) {
    for (int c = 0; c < 3; ++c) {
      const int a = mesh.F(f, c);
      const int b = mesh.F(f, (c + 1) % 3);
      edges.push_back({undirectedKey(a, b), f, a, b});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.key != y.key ? x.key < y.key : x.face < y.face;
  });
  return edges;
}

// Calls visit(first, last) for each run of half-edges that share one undirected edge.
template <typename Visit>
void forEachEdge(const std::vector<HalfEdge>& edges, Visit&& visit) {
  std::size_t begin = 0;
  while (begin < edges.size()) {
    std::size_t end = begin + 1;
    while (end < edges.size() && edges[end].key == edges[begin].key) ++end;
    visit(begin, end);
    begin = end;
  }
}

}  // namespace calvaria::detail
