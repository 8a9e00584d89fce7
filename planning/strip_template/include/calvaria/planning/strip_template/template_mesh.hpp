#pragma once
// The 3D template as a triangle mesh (template paper, figure 2f), for checking it on the plan and as
// an STL: each strip's region is triangulated by a constrained Delaunay triangulation in its flat
// pattern coordinates, the outline (its side curves and the joined ends, concave or not) as the
// constraint, and the triangles are lifted back onto the curves' points on the bone. The vertical
// strips stop at the horizontal strip's sides, so that no region is covered twice.

#include "calvaria/planning/mesh/tri_mesh.hpp"
#include "calvaria/planning/strip_template/strip_template.hpp"

namespace calvaria {

// Faces turned outwards, as the bone's. Throws Error when a strip's outline crosses itself.
TriMesh stripTemplateMesh(const StripTemplate& strips);

}  // namespace calvaria
