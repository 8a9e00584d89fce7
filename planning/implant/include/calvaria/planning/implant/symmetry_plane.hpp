#pragma once
// The mid-sagittal plane of a skull: the plane about which the skull is most nearly its own mirror
// image. Mirroring the healthy side through it gives the reference for a one-sided defect (implant
// paper, "skull mirroring").

#include <optional>

#include "calvaria/planning/geometry/plane.hpp"
#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria {

struct SymmetryPlaneOptions {
  int maxIterations = 50;
  std::size_t samples = 20000;       // points spread evenly by area over the skull (its surface, 4 times as dense, is the target)
  double inlierFraction = 0.8;       // the best-matching pairs that steer each step: ignores the defect
  std::optional<Eigen::Vector3d> excludeCentre;  // leave out bone near a known defect...
  double excludeRadius = 0.0;                    // ...within this radius, mm
  std::optional<Plane> initial;      // start here instead of trying the three principal axes
};

struct SymmetryPlaneResult {
  Plane plane;
  double rmsDistance = 0.0;  // mm, point-to-plane over the inlier pairs: how far the mirrored skull is from the skull
  int iterations = 0;
};

// Mirror ICP: reflect the samples through the current plane, pair each with its closest surface
// sample, fit the rigid motion that best moves the mirrored samples onto their partners' tangent
// planes (point-to-plane), and read the new plane off the composed improper motion. Without an
// initial plane, short runs from the principal axes and 13 spread directions pick the start, so the
// skull may come in any pose.
SymmetryPlaneResult estimateSymmetryPlane(const TriMesh& skull, const SymmetryPlaneOptions& options = {});

}  // namespace calvaria
