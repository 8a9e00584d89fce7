#pragma once
// One implant surface from its markers (implant paper, section II.C, "triangulation module"):
// constrained Delaunay triangulation in the patch plane with the edge-marker loop as the constraint,
// only the triangles inside the loop kept. CGAL's exact predicates make it robust to near-collinear
// markers.

#include <vector>

#include "calvaria/planning/implant/marker_proposal.hpp"
#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria {

struct MarkerSurface {
  TriMesh mesh;          // vertex i is marker i of the input; faces counter-clockwise seen from +axis
  int borderCount = 0;   // vertices 0 .. borderCount-1 are the border loop, in order
};

// `placed`: one side's markers, edge markers first in border order (see markersOf); their projection
// onto the patch plane is triangulated. `positions` (same order, e.g. after smoothing) become the
// vertices, so smoothing never changes which markers are neighbours. Throws Error naming the marker
// when the border crosses itself, two markers coincide, or a surface marker lies outside the border.
MarkerSurface triangulateMarkers(const std::vector<ImplantMarker>& placed, const Eigen::MatrixX3d& positions,
                                 const DefectPatch& patch);

}  // namespace calvaria
