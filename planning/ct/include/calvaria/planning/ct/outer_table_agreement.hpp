#pragma once
// How closely an outer bone surface follows the outer table of the full iso-surface: rays from the
// skull's centre, each compared where it first meets the two surfaces coming in from outside (the
// iso-surface's outermost hit is its outer table; the inner table lies behind it). The measure of the
// contour papers' claim that the filtered surface "fits well on the original CT data" and never runs
// on the inner table.
//
//   outer   the outer surface (open or closed), outward normals
//   iso     the full iso-surface of the same volume
//   →       the distances along each ray between the two hits, where both exist and the outer
//           surface's hit faces outwards

#include <Eigen/Core>

#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria {

struct OuterTableAgreementOptions {
  int rays = 20000;          // directions, evenly spread over the sphere
  double toleranceMm = 1.0;  // "within one voxel"
};

struct OuterTableAgreement {
  int rays = 0, compared = 0;
  double medianMm = 0.0, meanMm = 0.0, p95Mm = 0.0, maximumMm = 0.0;  // |outer − iso| along the ray
  double withinTolerance = 0.0;  // share of the compared rays
  double insideShare = 0.0;      // the outer surface more than the tolerance inside the outer table
  double outsideShare = 0.0;     // more than the tolerance outside it (bridging a gap, or wrong)
};

OuterTableAgreement compareWithOuterTable(const TriMesh& outer, const TriMesh& iso, const Eigen::Vector3d& centre,
                                          const OuterTableAgreementOptions& options = {});

}  // namespace calvaria
