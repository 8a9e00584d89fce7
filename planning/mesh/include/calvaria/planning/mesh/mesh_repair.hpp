#pragma once
// Cleaning meshes as they come from files: welding STL's unshared vertices, removing degenerate and
// unused elements, making face orientation consistent.

#include <cstddef>
#include <vector>

#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria {

struct WeldResult {
  TriMesh mesh;
  std::vector<int> vertexMap;        // #V(input): index of each input vertex in the welded mesh
  std::size_t mergedVertices = 0;    // input vertices folded into another one
  std::size_t collapsedFaces = 0;    // faces removed because two of their corners merged
};

// Merges vertices closer than `tolerance` mm (0: bit-identical positions only, as STL needs). Each
// welded vertex keeps the position of the first input vertex of its cluster, so the result does not
// depend on hash order. Faces whose corners merge are removed unless `keepCollapsedFaces` (readers keep
// them, so that `info` can report what the file held).
WeldResult weldVertices(const TriMesh& mesh, double tolerance, bool keepCollapsedFaces = false);

// Faces with a repeated vertex index or (near) zero area: twice the area at most
// `relativeTolerance` times the squared longest edge, i.e. collinear corners.
std::vector<int> degenerateFaces(const TriMesh& mesh, double relativeTolerance = 1e-12);

// Removes the given faces (indices in any order, duplicates allowed).
void removeFaces(TriMesh& mesh, const std::vector<int>& faces);

// Removes vertices no face uses and renumbers faces. Returns how many were removed.
std::size_t removeUnusedVertices(TriMesh& mesh);

// The faces with keep[f] set, in their order, with only the vertices they use.
TriMesh keptFaces(const TriMesh& mesh, const std::vector<bool>& keep);

struct OrientResult {
  std::size_t flippedFaces = 0;
  bool orientable = true;  // false when some component cannot be oriented (Möbius-like)
};

// Flips faces so that neighbours across manifold edges agree, component by component; then flips each
// closed component whose signed volume is negative so that its normals point outward.
OrientResult orientConsistently(TriMesh& mesh);

}  // namespace calvaria
