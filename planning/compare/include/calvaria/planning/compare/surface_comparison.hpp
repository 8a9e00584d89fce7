#pragma once
// One comparison of paper 002's protocol (2.2, table 2): surface A against surface B. A's points
// (a mesh's vertices or a cloud's points) are thinned on a grid, moved onto B (by ICP, from landmarks
// or not at all, as the thickness comparisons), and each one's closest-point distance to B is
// measured, signed by B's outward normal.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "calvaria/planning/compare/deviation_statistics.hpp"
#include "calvaria/planning/compare/grid_thinning.hpp"
#include "calvaria/planning/compare/icp_alignment.hpp"
#include "calvaria/planning/compare/landmark_alignment.hpp"
#include "calvaria/planning/compare/rigid_motion.hpp"
#include "calvaria/planning/compare/surface_distance.hpp"
#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria {

enum class AlignmentMethod { None, Icp, LandmarksThenIcp };
const char* alignmentMethodName(AlignmentMethod method);  // "none", "icp", "landmarks+icp"

// Only part of A is measured: the points (after alignment, so in B's frame) inside a closed mask
// mesh, and/or within a distance of a point.
struct ComparisonRegion {
  std::optional<TriMesh> mask;
  std::optional<Eigen::Vector3d> centre;
  double radiusMm = 0.0;
  bool empty() const { return !mask && !centre; }
};

struct ComparisonOptions {
  AlignmentMethod alignment = AlignmentMethod::Icp;
  LandmarkPairs landmarks;            // for LandmarksThenIcp
  double thinningMm = kThinningGridMm;  // 0: every point
  IcpOptions icp;
  ComparisonRegion region;
};

struct SurfaceComparison {
  AlignmentMethod method = AlignmentMethod::Icp;
  RigidMotion motion;                   // takes A onto B
  double alignmentRmsMm = 0.0;          // ICP's, or the landmarks' when there is no ICP; 0 without alignment
  std::optional<double> landmarkRmsMm;  // of the landmark pairs after the whole alignment
  int iterations = 0;
  std::size_t pointsOfA = 0;            // before thinning
  std::size_t pointsAfterThinning = 0;
  Eigen::MatrixX3d points;              // the points measured, A's frame
  std::vector<double> signedMm;         // one per point
  DeviationStatistics statistics;
  DeviationHistogram histogram;
  std::vector<double> vertexSignedMm;   // every vertex of A, for a colour map
  double alignmentSeconds = 0.0, measuringSeconds = 0.0;  // for the benchmarks; B's index counts with the alignment
};

// Throws Error for an empty A, a region that keeps no point, or where the alignment fails (see
// alignByIcp and alignLandmarks).
SurfaceComparison compareSurfaces(const TriMesh& a, const TriMesh& b, const ComparisonOptions& options = {});
// The same against B's index made once, for several comparisons with one B.
SurfaceComparison compareSurfaces(const TriMesh& a, const DistanceTarget& b, const ComparisonOptions& options = {});

}  // namespace calvaria
