#pragma once
// The frame an implant is designed in: the defect's centre on the outer bone surface and the outward
// axis through it. Markers are placed along rays parallel to the axis, and the patch is flattened
// onto the plane across the axis for the Delaunay triangulation.

#include <Eigen/Geometry>

namespace calvaria {

struct DefectPatch {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // mm, LPS, about on the missing outer surface
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   // unit, pointing out of the head
  Eigen::Vector3d u = Eigen::Vector3d::UnitX();      // unit, across the axis
  Eigen::Vector3d v = Eigen::Vector3d::UnitY();      // axis × u: (u, v, axis) is right-handed

  static DefectPatch from(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis) {
    DefectPatch patch;
    patch.centre = centre;
    patch.axis = axis.normalized();
    patch.u = patch.axis.unitOrthogonal();
    patch.v = patch.axis.cross(patch.u);
    return patch;
  }
  // Position across the axis (the parameter plane) and height along it.
  Eigen::Vector2d flatten(const Eigen::Vector3d& p) const { return {u.dot(p - centre), v.dot(p - centre)}; }
  double height(const Eigen::Vector3d& p) const { return axis.dot(p - centre); }
  Eigen::Vector3d lift(const Eigen::Vector2d& q, double h) const { return centre + q.x() * u + q.y() * v + h * axis; }
};

}  // namespace calvaria
