#pragma once
// Edge topology of a triangle mesh: boundaries, non-manifold edges, orientation and components.
// The mesh must have shared vertices (weld an STL first: see mesh_repair.hpp).

#include <array>
#include <cstddef>
#include <vector>

#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria {

using Edge = std::array<int, 2>;

struct EdgeTopology {
  std::size_t edgeCount = 0;           // undirected edges
  std::vector<Edge> boundaryEdges;     // used by one face, directed as in that face
  std::vector<Edge> nonManifoldEdges;  // used by three or more faces, (low, high) vertex order
  std::size_t inconsistentEdges = 0;   // two faces traverse the edge in the same direction
};

EdgeTopology edgeTopology(const TriMesh& mesh);

// Closed, manifold along every edge, consistently oriented and non-empty: edge topology only, without
// the rest of the statistics.
bool isWatertight(const TriMesh& mesh);

// Closed loops of boundary vertices, each in the direction of its faces. Boundary vertices shared by
// more than one loop (a pinch) start a new loop rather than joining two.
std::vector<std::vector<int>> boundaryLoops(const TriMesh& mesh);

struct Components {
  std::vector<int> faceComponent;  // #F component index of each face, 0..count-1, largest first
  std::vector<std::size_t> faceCounts;  // faces per component, descending
  int count = 0;
};

// Faces connected through shared vertices.
Components connectedComponents(const TriMesh& mesh);

// The connected parts of a mesh as meshes of their own (each with only its own vertices), largest
// first by face count.
std::vector<TriMesh> connectedParts(const TriMesh& mesh);

// Everything `calvaria info` prints about a mesh.
struct MeshStatistics {
  std::size_t vertices = 0;
  std::size_t faces = 0;
  int components = 0;
  std::size_t boundaryEdges = 0;
  std::size_t boundaryLoops = 0;
  std::size_t nonManifoldEdges = 0;
  std::size_t inconsistentEdges = 0;
  std::size_t degenerateFaces = 0;
  bool watertight = false;  // closed, manifold, consistently oriented, non-empty
  BoundingBox bounds;
  double area = 0.0;    // mm²
  double volume = 0.0;  // mm³, signed; meaningful when watertight
};

MeshStatistics meshStatistics(const TriMesh& mesh);

}  // namespace calvaria
