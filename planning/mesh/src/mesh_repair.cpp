#include "calvaria/planning/mesh/mesh_repair.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <queue>
#include <unordered_map>

#include "calvaria/planning/mesh/half_edge_table.hpp"

namespace calvaria {
namespace {

std::uint64_t mix(std::uint64_t h) {  // splitmix64 finaliser: a cheap, well-spread hash
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ull;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebull;
  return h ^ (h >> 31);
}

std::uint64_t hashPosition(const Eigen::RowVector3d& p) {
  std::uint64_t h = 0;
  for (int k = 0; k < 3; ++k) h = mix(h ^ std::bit_cast<std::uint64_t>(p[k] + 0.0));  // +0.0 folds -0 into 0
  return h;
}

// Exact welding with an open-addressing table: STL files of millions of triangles weld in tens of ms.
std::vector<int> weldExact(const Eigen::MatrixX3d& V, std::vector<int>& representatives) {
  const auto n = static_cast<std::size_t>(V.rows());
  const std::size_t capacity = std::bit_ceil(std::max<std::size_t>(16, 2 * n));
  std::vector<int> slots(capacity, -1);  // index into representatives
  std::vector<int> map(n);
  for (std::size_t v = 0; v < n; ++v) {
    const Eigen::RowVector3d p = V.row(static_cast<Eigen::Index>(v)) + Eigen::RowVector3d::Zero();
    std::size_t slot = hashPosition(p) & (capacity - 1);
    while (true) {
      const int r = slots[slot];
      if (r < 0) {
        slots[slot] = static_cast<int>(representatives.size());
        map[v] = static_cast<int>(representatives.size());
        representatives.push_back(static_cast<int>(v));
        break;
      }
      if (V.row(representatives[static_cast<std::size_t>(r)]) == p) {
        map[v] = r;
        break;
      }
      slot = (slot + 1) & (capacity - 1);
    }
  }
  return map;
}

// Welding within a tolerance on a grid of cells one tolerance wide: a vertex joins the first earlier
// representative within reach among the 27 surrounding cells.
std::vector<int> weldWithinTolerance(const Eigen::MatrixX3d& V, double tolerance, std::vector<int>& representatives) {
  struct CellHash {
    std::size_t operator()(const Eigen::Vector3<std::int64_t>& c) const {
      return mix(mix(mix(static_cast<std::uint64_t>(c[0])) ^ static_cast<std::uint64_t>(c[1])) ^
                 static_cast<std::uint64_t>(c[2]));
    }
  };
  std::unordered_map<Eigen::Vector3<std::int64_t>, std::vector<int>, CellHash> cells;
  const double squared = tolerance * tolerance;
  std::vector<int> map(static_cast<std::size_t>(V.rows()));
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    const Eigen::Vector3<std::int64_t> cell = (V.row(v).transpose() / tolerance).array().floor().cast<std::int64_t>();
    int found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx)
      for (int dy = -1; dy <= 1 && found < 0; ++dy)
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          auto it = cells.find(cell + Eigen::Vector3<std::int64_t>(dx, dy, dz));
          if (it == cells.end()) continue;
          for (int r : it->second)
            if ((V.row(representatives[static_cast<std::size_t>(r)]) - V.row(v)).squaredNorm() <= squared &&
                (found < 0 || r < found))
              found = r;
        }
    if (found < 0) {
      found = static_cast<int>(representatives.size());
      representatives.push_back(static_cast<int>(v));
      cells[cell].push_back(found);
    }
    map[static_cast<std::size_t>(v)] = found;
  }
  return map;
}

}  // namespace

WeldResult weldVertices(const TriMesh& mesh, double tolerance, bool keepCollapsedFaces) {
  WeldResult result;
  std::vector<int> representatives;
  result.vertexMap = tolerance > 0.0 ? weldWithinTolerance(mesh.V, tolerance, representatives)
                                     : weldExact(mesh.V, representatives);
  result.mergedVertices = static_cast<std::size_t>(mesh.V.rows()) - representatives.size();

  result.mesh.V.resize(static_cast<Eigen::Index>(representatives.size()), 3);
  for (std::size_t r = 0; r < representatives.size(); ++r)
    result.mesh.V.row(static_cast<Eigen::Index>(r)) = mesh.V.row(representatives[r]);

  result.mesh.F.resize(mesh.F.rows(), 3);
  Eigen::Index kept = 0;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const int a = result.vertexMap[static_cast<std::size_t>(mesh.F(f, 0))];
    const int b = result.vertexMap[static_cast<std::size_t>(mesh.F(f, 1))];
    const int c = result.vertexMap[static_cast<std::size_t>(mesh.F(f, 2))];
    if (a == b || b == c || a == c) {
      ++result.collapsedFaces;
      if (!keepCollapsedFaces) continue;
    }
    result.mesh.F.row(kept++) << a, b, c;
  }
  result.mesh.F.conservativeResize(kept, 3);
  return result;
}

std::vector<int> degenerateFaces(const TriMesh& mesh, double relativeTolerance) {
  std::vector<int> faces;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const int a = mesh.F(f, 0), b = mesh.F(f, 1), c = mesh.F(f, 2);
    if (a == b || b == c || a == c) {
      faces.push_back(static_cast<int>(f));
      continue;
    }
    const Eigen::Vector3d pa = mesh.V.row(a), pb = mesh.V.row(b), pc = mesh.V.row(c);
    const double longest = std::max({(pb - pa).squaredNorm(), (pc - pb).squaredNorm(), (pa - pc).squaredNorm()});
    if ((pb - pa).cross(pc - pa).norm() <= relativeTolerance * longest) faces.push_back(static_cast<int>(f));
  }
  return faces;
}

void removeFaces(TriMesh& mesh, const std::vector<int>& faces) {
  std::vector<bool> drop(static_cast<std::size_t>(mesh.F.rows()), false);
  for (int f : faces) drop[static_cast<std::size_t>(f)] = true;
  Eigen::Index kept = 0;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    if (!drop[static_cast<std::size_t>(f)]) mesh.F.row(kept++) = mesh.F.row(f);
  mesh.F.conservativeResize(kept, 3);
}

std::size_t removeUnusedVertices(TriMesh& mesh) {
  std::vector<int> newIndex(static_cast<std::size_t>(mesh.V.rows()), -1);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) newIndex[static_cast<std::size_t>(mesh.F(f, c))] = 0;
  Eigen::Index next = 0;
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    if (newIndex[static_cast<std::size_t>(v)] < 0) continue;
    newIndex[static_cast<std::size_t>(v)] = static_cast<int>(next);
    mesh.V.row(next++) = mesh.V.row(v);
  }
  const auto removed = static_cast<std::size_t>(mesh.V.rows() - next);
  mesh.V.conservativeResize(next, 3);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) mesh.F(f, c) = newIndex[static_cast<std::size_t>(mesh.F(f, c))];
  return removed;
}

TriMesh keptFaces(const TriMesh& mesh, const std::vector<bool>& keep) {
  std::vector<int> dropped;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    if (!keep[static_cast<std::size_t>(f)]) dropped.push_back(static_cast<int>(f));
  TriMesh kept = mesh;
  removeFaces(kept, dropped);
  removeUnusedVertices(kept);
  return kept;
}

OrientResult orientConsistently(TriMesh& mesh) {
  const auto faceCount = static_cast<std::size_t>(mesh.F.rows());
  struct Neighbour {
    int face;
    bool sameDirection;  // the two faces run along the shared edge the same way: they disagree
  };
  std::vector<std::vector<Neighbour>> neighbours(faceCount);
  std::vector<bool> touchesOpenEdge(faceCount, false);
  const std::vector<detail::HalfEdge> edges = detail::sortedHalfEdges(mesh);
  detail::forEachEdge(edges, [&](std::size_t first, std::size_t last) {
    if (last - first == 2) {
      const detail::HalfEdge& x = edges[first];
      const detail::HalfEdge& y = edges[first + 1];
      const bool same = x.from == y.from;
      neighbours[static_cast<std::size_t>(x.face)].push_back({y.face, same});
      neighbours[static_cast<std::size_t>(y.face)].push_back({x.face, same});
    } else {
      for (std::size_t e = first; e < last; ++e) touchesOpenEdge[static_cast<std::size_t>(edges[e].face)] = true;
    }
  });

  OrientResult result;
  std::vector<int> flip(faceCount, -1);  // -1 unvisited, 0 keep, 1 flip
  for (std::size_t seed = 0; seed < faceCount; ++seed) {
    if (flip[seed] >= 0) continue;
    std::vector<int> component{static_cast<int>(seed)};
    bool closed = !touchesOpenEdge[seed];
    flip[seed] = 0;
    std::queue<int> frontier;
    frontier.push(static_cast<int>(seed));
    while (!frontier.empty()) {
      const int f = frontier.front();
      frontier.pop();
      for (const Neighbour& n : neighbours[static_cast<std::size_t>(f)]) {
        const int wanted = flip[static_cast<std::size_t>(f)] ^ (n.sameDirection ? 1 : 0);
        int& current = flip[static_cast<std::size_t>(n.face)];
        if (current < 0) {
          current = wanted;
          component.push_back(n.face);
          closed = closed && !touchesOpenEdge[static_cast<std::size_t>(n.face)];
          frontier.push(n.face);
        } else if (current != wanted) {
          result.orientable = false;
        }
      }
    }
    for (int f : component)
      if (flip[static_cast<std::size_t>(f)] == 1) mesh.F.row(f) = Eigen::RowVector3i(mesh.F(f, 0), mesh.F(f, 2), mesh.F(f, 1));
    if (closed) {
      // Signed volume of the closed component, against one of its own vertices to keep terms small.
      const Eigen::Vector3d origin = mesh.V.row(mesh.F(component.front(), 0));
      double sixTimesVolume = 0.0;
      for (int f : component) {
        const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)).transpose() - origin;
        const Eigen::Vector3d b = mesh.V.row(mesh.F(f, 1)).transpose() - origin;
        const Eigen::Vector3d c = mesh.V.row(mesh.F(f, 2)).transpose() - origin;
        sixTimesVolume += a.dot(b.cross(c));
      }
      if (sixTimesVolume < 0.0) {
        for (int f : component) {
          mesh.F.row(f) = Eigen::RowVector3i(mesh.F(f, 0), mesh.F(f, 2), mesh.F(f, 1));
          flip[static_cast<std::size_t>(f)] ^= 1;
        }
      }
    }
    for (int f : component) result.flippedFaces += static_cast<std::size_t>(flip[static_cast<std::size_t>(f)]);
  }
  return result;
}

}  // namespace calvaria
