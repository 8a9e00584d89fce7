#pragma once
// A boolean's exact intersection points can fall a hair apart (a plate's grid line passing just by a
// drilled cylinder's corner): edges a thousandth of a millimetre long, whose ends round to the same
// point when the mesh is written as STL's floats, so that the file read back is no longer closed.
// Collapsing them first keeps the solid closed at a change far below any printer's resolution.

#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria {

// Well above a float's spacing at a skull's coordinates (6e-5 mm at 500 mm), well under a print's detail.
inline constexpr double kShortestEdgeMm = 1e-3;

// `mesh`: watertight 2-manifold. Collapses every edge shorter than `shortestMm` that can be collapsed
// without changing the topology (CGAL's link condition), into its midpoint. The result is watertight.
// Throws Error for a mesh that is not a closed 2-manifold.
TriMesh withoutShortEdges(const TriMesh& mesh, double shortestMm = kShortestEdgeMm);

}  // namespace calvaria
