#pragma once
// The outer surface of a bone segment, as the template paper keeps it before drawing strips on it
// (its figure 2a): from a seed triangle on the outside, neighbours across shared edges are taken in
// while the angle between their normals and the normal of the triangle they are reached from stays
// below a threshold (25°, the paper's value). The sharp turn where the outer table meets a cut face
// or the bone's rim stops the growing, so that a segment with thickness keeps only its outside.
//
//   segment   a closed (or open) triangle mesh with shared vertices, outward normals
//   centre    a point inside the skull (its centre): the automatic seed faces away from it
//   →         the grown faces as an open mesh, their indices in the segment, the seed and the area

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "calvaria/planning/tri_mesh.hpp"

namespace calvaria {

inline constexpr double kGrowingThresholdDegrees = 25.0;  // the template paper's value

struct OuterSurfaceOptions {
  double thresholdDegrees = kGrowingThresholdDegrees;
  std::optional<int> seedFace;  // a face of the segment; otherwise outermostFace()
};

struct OuterSurface {
  TriMesh surface;         // the grown faces, oriented as in the segment, unused vertices dropped
  std::vector<int> faces;  // their indices in the segment, ascending
  int seedFace = -1;
  double area = 0.0;       // mm²
};

// The face that stands farthest out from `centre` along its own normal ((centroid − centre)·normal
// largest): on a skull segment, a face of the outer table turned away from the head's centre.
int outermostFace(const TriMesh& segment, const Eigen::Vector3d& centre);

// Throws Error for an empty segment, a seed that is not one of its faces, or a threshold outside
// (0°, 180°).
OuterSurface growOuterSurface(const TriMesh& segment, const Eigen::Vector3d& centre, const OuterSurfaceOptions& options = {});

}  // namespace calvaria
