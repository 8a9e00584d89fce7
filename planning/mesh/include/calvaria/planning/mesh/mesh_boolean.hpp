#pragma once
// Booleans of closed triangle meshes by CGAL's corefinement (exact predicates, so that which side of
// a surface a point lies on is never decided by a rounding error). The inputs must be watertight and
// bound a volume; the result is closed and consistently oriented, or an Error says why not.

#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria {

// The part of `a` outside `b`.
TriMesh meshDifference(const TriMesh& a, const TriMesh& b);

// The part of `a` inside `b`.
TriMesh meshIntersection(const TriMesh& a, const TriMesh& b);

}  // namespace calvaria
