#pragma once
// Osteotomies by planes: a closed bone mesh split by a plane into the parts on either side, each
// closed again by a cap over the cut face, and the saw's kerf taken out between two parallel cuts.
// The results are always watertight and consistently oriented: the cut points are shared by both
// sides, and each cap is triangulated (CGAL constrained Delaunay, loops nested as the bone's outer
// and inner tables make them) from exactly the points the cut made.

#include <vector>

#include "calvaria/planning/geometry/plane.hpp"
#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria {

struct PlaneSplit {
  TriMesh below;  // where the plane's normal points away from: signedDistance < 0, capped
  TriMesh above;  // signedDistance > 0, capped
  double capArea = 0.0;     // mm², of the cut face (the same on both sides)
  double planeShift = 0.0;  // mm the plane was moved along its normal to miss the mesh's vertices
};

// Splits a watertight mesh. A plane through vertices is moved by at most a micrometre so that no
// vertex lies on it (the cut then makes no zero-length edges); `planeShift` says by how much. An
// empty side means the plane missed the mesh. Throws Error when the mesh is not watertight or the
// cut face cannot be capped (the mesh intersects itself on the plane).
PlaneSplit splitByPlane(const TriMesh& closed, const Plane& plane);

// What one cut makes of one closed piece.
struct PieceCut {
  std::vector<TriMesh> parts;  // the connected parts left, each watertight
  double kerfVolume = 0.0;     // mm³ the saw took out
  double capArea = 0.0;        // mm², of the cut face at the plane itself
};

// Cuts a watertight piece by a plane, taking out a kerf of the given width (0 for none) centred on it.
PieceCut cutPieceByPlane(const TriMesh& piece, const Plane& plane, double kerfMm);

}  // namespace calvaria
