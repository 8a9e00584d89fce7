#pragma once
// The surface mesh the contour papers build from their spline set (000, section 2.1; 002, figure 2d):
// a fixed number of points on each slice's spline, each layer's points matched to the next layer's by
// the cyclic shift (and direction) that minimises the sum of squared pair distances, a quadrilateral
// between every two matched pairs, and the top layer closed by a Delaunay triangulation. The mesh keeps
// its quads for the tools that want them; triangulated() splits each along its shorter diagonal.
//
//   layers   closed rings of points, one per slice from the bottom up, all with the same number of
//            points; each is made counter-clockwise seen from above (the slice normal's tip), so the
//            layers' correspondence is a cyclic shift
//   →        an open surface (the lowest ring is its border), outward normals

#include <Eigen/Core>
#include <string>
#include <vector>

#include "calvaria/planning/ct/slice_contours.hpp"
#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria {

inline constexpr int kPointsPerSpline = 100;  // paper 000's points per spline

struct QuadMesh {
  Eigen::MatrixX3d V;
  Eigen::MatrixX4i Q;  // quads, counter-clockwise seen from outside
  Eigen::MatrixX3i T;  // the top's triangles
  TriMesh triangulated() const;
};

// Wavefront OBJ text that keeps the quads (`f a b c d`) and the top's triangles: for tools that read
// quad meshes. Deterministic: coordinates to 1 µm.
std::string formatQuadObj(const QuadMesh& mesh);

struct SurfaceLayer {
  SliceFrame frame;
  std::vector<Eigen::Vector2d> points;  // in the frame's 2D coordinates
};

// How ring b's points best follow ring a's: b's point (shift + k) (or (shift − k) when reversed) pairs
// with a's point k.
struct LayerCorrespondence {
  int shift = 0;
  bool reversed = false;
  double sumSquaredMm2 = 0.0;
};
LayerCorrespondence correspondLayers(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b,
                                      bool allowReversal = true);

// Throws calvaria::Error for fewer than two layers, or layers of different sizes or under 3 points.
QuadMesh quadSurfaceFromLayers(const std::vector<SurfaceLayer>& layers, bool closeTop = true);

}  // namespace calvaria
