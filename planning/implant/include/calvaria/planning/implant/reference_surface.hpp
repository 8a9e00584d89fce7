#pragma once
// Reference surfaces for implant design (implant paper, step 1): what the bone looked like before the
// defect. Two ways are computed here: the skull mirrored through its mid-sagittal plane and fitted
// onto the bone around the defect (one-sided defects), and a least-squares sphere through the bone
// around the defect (defects at or across the midline, where mirroring has nothing to copy).

#include <Eigen/Geometry>

#include "calvaria/planning/geometry/plane.hpp"
#include "calvaria/planning/mesh/tri_mesh.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"

namespace calvaria {

// Where the defect is and which bone around it the reference must agree with.
struct DefectRegion {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // mm, LPS
  double radius = 20.0;                              // mm: the defect lies within this distance of the centre
  double ringWidth = 20.0;                           // mm of surrounding bone used to fit the reference
};

struct MirroredReference {
  TriMesh mesh;                    // the mirrored skull after the fit, outward facing, within 20 mm of the ring
  Eigen::Isometry3d fit = Eigen::Isometry3d::Identity();  // applied after the mirroring
  double rmsOnRing = 0.0;          // mm, point-to-plane, reference vs. bone on the surrounding ring
  int iterations = 0;
};

// Mirrors `skull` through `plane`, then rigidly fits the mirrored copy onto the skull using only the
// bone on the ring around the defect (trimmed point-to-plane ICP), so that a slightly asymmetric skull
// still gives a reference that meets the defect border.
MirroredReference mirroredReference(const TriMesh& skull, const Plane& plane, const DefectRegion& region);

struct SphereFit {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;
  double rmsResidual = 0.0;  // mm
};

// The sphere nearest in the least-squares sense to the points (algebraic fit, then Gauss-Newton on
// the geometric distances). Throws Error for fewer than 4 points or points on a plane.
SphereFit fitSphere(const Eigen::MatrixX3d& points);

// The sphere fitted to the outer table on the ring around the defect, as a shell of the bone's
// thickness there: the fitted sphere outward, a concentric one `boneThickness` further in facing
// inward (about 2 mm edges). Without a measurable inner table (a skull given as one surface) the
// shell is the sphere alone and boneThickness is 0.
struct SphereReference {
  TriMesh mesh;
  SphereFit sphere;
  double boneThickness = 0.0;  // mm, median over the ring, outer to inner table along the radius
  double bendAtCentre = 0.0;   // mm a bent sphere reference was moved along the patch axis at the patch centre (out: +)
};
SphereReference sphereReference(const SurfaceIndex& skull, const DefectRegion& region);
SphereReference sphereReference(const TriMesh& skull, const DefectRegion& region);
// The fit alone (sphere and bone thickness, no mesh), for references that mesh it their own way.
SphereReference fitRingSphere(const SurfaceIndex& skull, const DefectRegion& region);
// Segments around the equator of the sphere reference's mesh (sphereMesh takes half as many rings).
int sphereReferenceSegments(double radius);

}  // namespace calvaria
