#pragma once
// A rigid motion x' = R x + t: what an alignment finds and a report states (as a 4×4 matrix).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace calvaria {

struct RigidMotion {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Eigen::Vector3d apply(const Eigen::Vector3d& p) const { return rotation * p + translation; }
  // This motion followed by `next`.
  RigidMotion then(const RigidMotion& next) const { return {next.rotation * rotation, next.rotation * translation + next.translation}; }
  RigidMotion inverse() const { return {rotation.transpose(), -(rotation.transpose() * translation)}; }
  Eigen::Matrix4d matrix() const {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topLeftCorner<3, 3>() = rotation;
    m.topRightCorner<3, 1>() = translation;
    return m;
  }
  // The angle of the rotation, degrees.
  double angleDegrees() const { return Eigen::AngleAxisd(rotation).angle() * 180.0 / 3.14159265358979323846; }
};

// Every row of `points` moved.
Eigen::MatrixX3d moved(const Eigen::MatrixX3d& points, const RigidMotion& motion);

}  // namespace calvaria
