#pragma once
// A polygon grown by a distance, as a triangulated region on a square grid: the points within
// `distance` of the polygon or inside it, cut out of the grid by marching squares on the signed
// distance, so that the border is smooth (its vertices interpolated on the grid's edges, or nodes
// moved onto it where they lie within a twentieth of a square, so that no triangle is a sliver) and the
// inside is the grid's own squares. A cranioplasty plate's outline is its defect grown by the overlap
// onto sound bone, and the plate is a height field over this triangulation.

#include <Eigen/Core>
#include <functional>
#include <vector>

namespace calvaria {

struct GridRegion {
  std::vector<Eigen::Vector2d> vertices;
  std::vector<bool> gridNode;              // per vertex: a node of the grid (moved onto the border or not), not a crossing on an edge
  std::vector<Eigen::Vector3i> triangles;  // counter-clockwise
  std::vector<std::vector<int>> borders;   // closed loops of vertex indices, the outer one first, counter-clockwise
};

// `polygon`: a closed loop (its last point not repeating the first), either orientation, at least 3
// points. `distance` ≥ 0, `gridMm` > 0. Throws Error for a bad polygon or grid, or a grid of more than
// 16 million squares.
GridRegion triangulateGrownPolygon(const std::vector<Eigen::Vector2d>& polygon, double distance, double gridMm);

// The same grown by a distance that varies round the polygon: `distanceAt(q)` for the points q about
// to be taken in or left out (a smooth function of where q lies, 0 to `largest`, which bounds it).
GridRegion triangulateGrownPolygon(const std::vector<Eigen::Vector2d>& polygon, const std::function<double(const Eigen::Vector2d&)>& distanceAt,
                                   double largest, double gridMm);

// The signed distance from `q` to the polygon's border: negative inside.
double signedDistanceToPolygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& q);

}  // namespace calvaria
