#pragma once
// Small meshes made by code, shared by every test and benchmark: each has known, exact properties.

#include <Eigen/Geometry>

#include "calvaria/planning/mesh/tri_mesh.hpp"
#include "calvaria/planning/volume/volume.hpp"

namespace calvaria::testing {

// Regular tetrahedron-like corner tetrahedron (0,0,0), (a,0,0), (0,a,0), (0,0,a): volume a³/6.
TriMesh tetrahedron(double a = 10.0);

// Axis-aligned cube of the given edge length with one corner at the origin, 12 outward triangles.
TriMesh cube(double edge = 10.0);

// UV sphere of `radius` about `centre` with `rings` latitude bands and `segments` longitude steps.
TriMesh uvSphere(double radius = 10.0, int rings = 32, int segments = 64,
                 const Eigen::Vector3d& centre = Eigen::Vector3d::Zero());

// Flat disc in z = 0 with one boundary loop of `segments` vertices, fanned from its centre.
TriMesh openDisc(double radius = 10.0, int segments = 24);

// Two triangles that touch at one vertex only (a non-manifold vertex, manifold edges).
TriMesh bowTie();

// Three triangles sharing one edge (a non-manifold edge).
TriMesh fin();

// The cube with faces 0, 5 and 9 flipped.
TriMesh cubeWithFlippedFaces();

// The cube plus two zero-area slivers: one with a repeated index, one with collinear corners.
TriMesh cubeWithDegenerateSlivers();

// A spherical "skull" shell: the outer sphere and the inner one facing inward, bone between them.
TriMesh sphericalShell(double outerRadius, double innerRadius, int rings = 96, int segments = 192);

// An open patch of the cylinder of `radius` about the z axis: x = r cos θ, y = r sin θ for
// |θ| ≤ halfAngle (radians), 0 ≤ z ≤ height; faces outward, on a grid of 1° by 1 mm.
TriMesh cylinderPatch(double radius, double halfAngle, double height);

// An egg-shaped skull shell with 7 mm of bone, mirror-symmetric about x = 0 only: longer behind than
// in front (95/85 mm), taller above than below (75/60 mm), 70 mm to each side.
TriMesh eggSkull();

// Triangle soup: every face has its own three corners, as STL stores them.
TriMesh triangleSoup(const TriMesh& mesh);

// A float volume holding the signed "inside-ness" radius - |x - centre| of a ball (mm), so that the
// iso-surface at 0 is the sphere of that radius.
Volume ballVolume(double radius, const Eigen::Vector3d& spacing, const std::array<int, 3>& size,
                  const Eigen::Vector3d& centre);

// A sphere (a vault, 180 by 360 facets) split along an elliptic defect of half-widths a and b (mm along
// the sphere, about the direction `towards`): the skull keeps the faces outside it, the cap is the
// defect's own (a reconstruction across it); the whole turned by `pose` and moved to its translation.
struct CutSphere {
  TriMesh skull, cap;
};
CutSphere sphereWithDefect(double radius, double a, double b, const Eigen::Vector3d& towards,
                           const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity());

}  // namespace calvaria::testing
