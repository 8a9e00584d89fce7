#pragma once
// Osteotomies by planes: a closed bone mesh split by a plane into the parts on either side, each
// closed again by a cap over the cut face, and the saw's kerf taken out between two parallel cuts.
// The results are always watertight and consistently oriented: the cut points are shared by both
// sides, and each cap is triangulated (CGAL constrained Delaunay, loops nested as the bone's outer
// and inner tables make them) from exactly the points the cut made.

#include <span>
#include <vector>

#include "calvaria/planning/plane.hpp"
#include "calvaria/planning/tri_mesh.hpp"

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

struct PlaneCutOptions {
  double kerfMm = 0.0;  // width of bone the saw takes out, centred on each plane
  // Pieces smaller than this (slivers where a plane grazes the bone) are dropped and counted.
  double smallestSegmentMm3 = 1e-3;
};

struct PlaneCutResult {
  std::vector<TriMesh> segments;  // watertight, outward, largest first
  std::vector<double> volumes;    // mm³, of each segment
  double kerfVolume = 0.0;        // mm³ the saw took out
  double droppedVolume = 0.0;     // mm³ of the dropped slivers
  int droppedSegments = 0;
  double capArea = 0.0;           // mm², of all cut faces of the kerf-free cuts (at the planes themselves)
};

// Cuts by each plane in turn, across every piece made so far; each piece becomes the connected
// parts on either side.
PlaneCutResult cutByPlanes(const TriMesh& closed, std::span<const Plane> planes, const PlaneCutOptions& options = {});

}  // namespace calvaria
