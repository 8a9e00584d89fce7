#pragma once
// Craniectomy defects made on purpose: the bone inside a cutting solid (defect_tool.hpp) is removed
// through the full bone thickness and the cut faces are closed, and the removed bone is kept as ground
// truth. Tests, the bench, the demo and teachers get defects as patients have them this way: any wall
// (perpendicular, bevelled, carved as a ball, ragged) and any outline (round, oval, irregular).

#include "calvaria/planning/mesh/tri_mesh.hpp"
#include "calvaria/planning/volume/volume.hpp"

namespace calvaria {

enum class DefectShape {
  Sphere,    // bone carved away as a ball of the given radius about the centre: the wall slants, the
             // hole wider at the outer table than at the inner
  Cylinder,  // a saw cut along the local surface normal: perpendicular to the bone, or bevelled
};

struct DefectSpec {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // mm, LPS; on or near the outer bone surface
  double radius = 20.0;  // mm; of an oval or irregular outline, that of the circle of the same area
  DefectShape shape = DefectShape::Cylinder;
  // Cylinder: the wall leans this many degrees off the axis, the hole wider at the outer table (+)
  // or at the inner one (-): a bevelled saw cut.
  double bevelDegrees = 0.0;
  double raggedness = 0.0;          // mm the wall wanders in and out (a trauma's or a rongeur's edge)
  double aspect = 1.0;              // long to short axis of the outline (a decompressive craniectomy: up to 2.5)
  double orientationDegrees = 0.0;  // of the long axis, about the cut axis
  double irregularity = 0.0;        // fraction of the radius the outline wanders in and out
  unsigned seed = 1;                // of the raggedness and the irregularity
  double cylinderHalfLength = 40.0;  // mm to each side of the centre: deeper than the bone, short of the far side
  double cutResolution = 1.0;        // mm between the cutting shape's vertices along its rim
};

struct DefectResult {
  TriMesh defective;  // the skull with the hole, closed along the cut
  TriMesh piece;      // the removed bone, closed
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();  // cut axis used (the surface normal at the centre)
  double removedVolume = 0.0;                      // mm³
};

// Throws Error when the skull is not watertight or the shape removes no bone.
DefectResult makeDefect(const TriMesh& skull, const DefectSpec& spec);

// The same defect cut in a bone mask (voxels above `iso`): the bone removed voxel by voxel, as a
// segmentation program's eraser does, before any mesher sees it. Both masks hold 0 and 1.
struct MaskDefect {
  Volume defective;
  Volume piece;
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  double removedVolume = 0.0;  // mm³ of the removed voxels
};
// `axis`: out of the head at the centre (defectAxis() of a mesh of the mask). Throws Error when no
// bone is removed.
MaskDefect makeDefectInMask(const Volume& mask, double iso, const DefectSpec& spec, const Eigen::Vector3d& axis);

}  // namespace calvaria
