#pragma once
// Craniectomy defects made on purpose: the bone inside a sphere or a cylinder is removed through the
// full bone thickness and the cut faces are closed, and the removed bone is kept as ground truth.
// Tests, the demo and teachers get realistic defects to design implants for this way.

#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria {

enum class DefectShape {
  Sphere,    // a ball of the given radius about the centre
  Cylinder,  // a saw cut perpendicular to the bone: a cylinder along the local surface normal
};

struct DefectSpec {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // mm, LPS; on or near the outer bone surface
  double radius = 20.0;                              // mm
  DefectShape shape = DefectShape::Cylinder;
  double cylinderHalfLength = 40.0;  // mm to each side of the centre: deeper than the bone, short of the far side
  double cutResolution = 1.0;        // mm between the cutting shape's vertices along its rim
};

struct DefectResult {
  TriMesh defective;  // the skull with the hole, closed along the cut
  TriMesh piece;      // the removed bone, closed
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();  // cylinder axis used (the surface normal at the centre)
  double removedVolume = 0.0;                      // mm³
};

// Throws Error when the skull is not watertight or the shape removes no bone.
DefectResult makeDefect(const TriMesh& skull, const DefectSpec& spec);

}  // namespace calvaria
