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
#include <span>
#include <vector>

#include "calvaria/planning/geometry/plane.hpp"
#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria {

inline constexpr double kGrowingThresholdDegrees = 25.0;  // the template paper's value

struct OuterSurfaceOptions {
  double thresholdDegrees = kGrowingThresholdDegrees;
  std::optional<int> seedFace;  // a face of the segment; otherwise outermostFace()
  // Per face of the segment, non-zero: never taken, however gently it turns (the faces a saw cut,
  // where a rounded rim would otherwise let the growing run on round the edge). Empty: none.
  std::vector<char> excludedFaces;
};

struct OuterSurface {
  TriMesh surface;         // the grown faces, oriented as in the segment, unused vertices dropped
  std::vector<int> faces;  // their indices in the segment, ascending
  int seedFace = -1;
  double area = 0.0;       // mm²
};

// The face that stands farthest out from `centre` along its own normal ((centroid − centre)·normal
// largest): on a skull segment, a face of the outer table turned away from the head's centre.
// Faces flagged in `excluded` (if not empty) are passed over.
int outermostFace(const TriMesh& segment, const Eigen::Vector3d& centre, const std::vector<char>& excluded = {});

// The faces of the segment that lie on one of the planes or on a plane parallel to it at `offset`
// on either side (a saw's cut faces, half its kerf away from the cutting plane), as excludedFaces.
std::vector<char> facesOnPlanes(const TriMesh& segment, std::span<const Plane> planes, double offset);

// Throws Error for an empty segment, a seed that is not one of its faces (or is excluded), or a
// threshold outside (0°, 180°).
OuterSurface growOuterSurface(const TriMesh& segment, const Eigen::Vector3d& centre, const OuterSurfaceOptions& options = {});

// The part of another outer surface of the same bone (the outer table from CT contours, which never
// runs onto the inner table and spans small holes) that covers a grown outer surface: its faces whose
// centroid lies within `distanceMm` of the grown surface and over it (the way to its nearest point runs
// along the grown face's normal, not past the border along the bone). `faces` index `bone`. Throws
// Error where none covers it (another skull, another pose).
OuterSurface coveringOuterSurface(const TriMesh& bone, const OuterSurface& grown, double distanceMm = 2.0);

}  // namespace calvaria
