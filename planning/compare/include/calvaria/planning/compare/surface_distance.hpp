#pragma once
// The nearest point of a compared surface B and which side of it a point lies on. B is a triangle
// mesh (the distance is to its triangles) or a point cloud as a scanner writes it (the distance is to
// its nearest point, as closest-point deviation software measures between point sets).

#include <Eigen/Core>
#include <memory>

#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria {

struct NearestOnSurface {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // B's unit normal there, outward
  double distance = 0.0;                             // mm, unsigned
  double signedDistance = 0.0;                       // mm, positive outside B (along its normal)
};

// A cloud's normals come from the plane through its 12 nearest points, turned away from the cloud's
// centroid: "outside" for a skull, a die or a plate scanned from the side facing away from it.
inline constexpr int kCloudNormalNeighbours = 12;

class DistanceTarget {
 public:
  // A mesh (faces) or a point cloud (no faces, at least kCloudNormalNeighbours points); throws Error
  // otherwise. The shape is copied.
  explicit DistanceTarget(const TriMesh& meshOrCloud);
  ~DistanceTarget();
  DistanceTarget(DistanceTarget&&) noexcept;
  DistanceTarget& operator=(DistanceTarget&&) noexcept;

  // Safe to call from several threads at once.
  NearestOnSurface nearest(const Eigen::Vector3d& query) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace calvaria
