#pragma once
// Closed primitive solids as triangle meshes, outward facing: the cutting tools of defects and the
// shapes of tests.

#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria {

// UV sphere: `rings` latitude bands and `segments` longitude steps about the z axis.
TriMesh sphereMesh(const Eigen::Vector3d& centre, double radius, int rings, int segments);

// Capped cylinder whose axis runs through `centre` along `axis` (any length), `halfLength` mm to
// each side, with `segments` steps around.
TriMesh cylinderMesh(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double radius, double halfLength,
                     int segments);

}  // namespace calvaria
