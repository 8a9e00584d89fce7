#pragma once
// Whether a closed mesh crosses itself, decided with CGAL's exact predicates: a printed part must
// not, and a slicer would silently do something with it.

#include <cstddef>

#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria {

// Number of pairs of faces that intersect other than along shared edges or vertices (0: none).
std::size_t selfIntersectingFacePairs(const TriMesh& mesh);

}  // namespace calvaria
