#pragma once
// Osteotomies along a cut path: a line the surgeon draws on the bone, as a saw or a burr follows a
// curve (a bone flap, a fronto-orbital bar). The path is resampled on the surface, extruded along
// the surface normal (smoothed along the path) from above the outer table to just past the inner
// table, given the kerf's width, and that solid is taken out of the bone by an exact boolean (CGAL
// corefinement). What the kerf separates becomes separate segments; an open path that separates
// nothing leaves a groove.

#include <Eigen/Core>
#include <vector>

#include "calvaria/planning/cutting/plane_cut.hpp"
#include "calvaria/planning/mesh/tri_mesh.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"

namespace calvaria {

struct CutPath {
  std::vector<Eigen::Vector3d> points;  // on or near the bone surface, mm, in drawing order
  bool closed = false;                  // the last point joins the first

  bool operator==(const CutPath&) const = default;
};

// How the saw follows a path; a plan can override each.
struct CutPathOptions {
  double spacingMm = 1.0;          // the path is resampled on the surface at this spacing (at least the kerf)
  double aboveSurfaceMm = 3.0;     // the blade starts this far above the outer table
  double pastInnerTableMm = 2.0;   // and ends this far past the inner table
  double deepestCutMm = 20.0;      // depth below the outer table where no inner table is found
  double normalSmoothingMm = 6.0;  // the surface normal is averaged over this arc length on each side
  double farthestOffBoneMm = 5.0;  // a drawn point farther than this from the bone is refused

  bool operator==(const CutPathOptions&) const = default;
};

// The narrowest kerf a path can be cut with (the blade must have a width).
inline constexpr double kNarrowestPathKerfMm = 0.05;

// The solid the saw takes out: closed, outward and free of self-intersections. Throws Error when the
// path has fewer than two points, non-finite coordinates, a point off the bone, or crosses itself
// or turns too sharply for the kerf.
TriMesh sawKerfAlongPath(const SurfaceIndex& bone, const CutPath& path, double kerfMm, const CutPathOptions& options = {});

// Takes a kerf solid (sawKerfAlongPath) out of a watertight piece.
PieceCut cutPieceByKerf(const TriMesh& piece, const TriMesh& kerf);

}  // namespace calvaria
