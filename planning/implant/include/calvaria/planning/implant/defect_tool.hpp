#pragma once
// The solid a defect removes, as defects come in patients: a trephine or saw cut perpendicular to the
// bone, a bevelled cut (wider at the outer table, or at the inner one), bone carved away as a ball,
// a ragged wall; a round, oval (a decompressive craniectomy) or irregular outline. It is described by
// its radius about the cut axis as a function of the direction about the axis and the height along
// it, so that the same solid cuts a mesh (as a closed mesh, mesh_boolean.hpp) and a voxel mask
// (contains()), and tests and the bench vary each axis on its own.

#include <array>
#include <vector>

#include "calvaria/planning/implant/defect.hpp"
#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria {

class DefectTool {
 public:
  // `axis` points out of the head at the centre (the surface normal there: defectAxis()).
  DefectTool(const DefectSpec& spec, const Eigen::Vector3d& axis);

  // mm from the axis to the tool's wall in direction `angle` (radians about the axis, from u()) at
  // `height` mm along the axis (out of the head: +); 0 beyond the tool's ends.
  double radiusAt(double angle, double height) const;
  bool contains(const Eigen::Vector3d& point) const;
  // The closed, outward tool mesh: rings about the axis every cutResolution mm, closed at both ends.
  TriMesh mesh() const;

  double lowest() const { return lowest_; }    // mm along the axis where the tool ends inside the head
  double highest() const { return highest_; }  // and outside it
  const Eigen::Vector3d& axis() const { return axis_; }
  const Eigen::Vector3d& u() const { return u_; }

 private:
  double outlineAt(double angle) const;   // the outline's radius, before the wall shapes it
  double noiseAt(double angle, double height) const;

  DefectSpec spec_;
  Eigen::Vector3d axis_, u_, v_;
  double lowest_ = 0.0, highest_ = 0.0;
  double outlineScale_ = 1.0;  // makes the outline's area that of a circle of spec.radius
  struct Wave {
    int turns;          // about the axis
    double perMm;       // radians per mm along the axis
    double phase;
    double amplitude;   // mm (noise) or fraction of the radius (outline)
  };
  std::vector<Wave> outlineWaves_, wallWaves_;
};

// The outward surface normal of the skull's outer table near `centre`: the cut axis of a defect.
Eigen::Vector3d defectAxis(const TriMesh& skull, const Eigen::Vector3d& centre, double reach);

}  // namespace calvaria
