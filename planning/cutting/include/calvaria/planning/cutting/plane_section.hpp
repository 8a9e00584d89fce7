#pragma once
// The curves where a plane cuts a mesh: the line a cutting plane draws on the bone while it is placed,
// and the outline of a section.
//
//   mesh   V #V by 3 vertex positions (mm), F #F by 3 triangles
//   plane  oriented plane (unit normal)
//   →      polylines in order along the cut; on a closed mesh every curve is closed (its last point
//          joins its first), where the mesh has a border a curve may end there

#include <vector>

#include "calvaria/planning/geometry/plane.hpp"
#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria {

struct SectionCurve {
  std::vector<Eigen::Vector3d> points;
  bool closed = false;
  double length() const;  // mm, with the closing segment when closed
};

struct PlaneSection {
  std::vector<SectionCurve> curves;  // longest first
};

// A vertex exactly on the plane counts as lying on the normal's side, so that every crossing is a
// proper one and the curves never fork.
PlaneSection planeSection(const TriMesh& mesh, const Plane& plane);

}  // namespace calvaria
