#pragma once
// An oriented plane in patient space, mm.

#include <Eigen/Core>

namespace calvaria {

struct Plane {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  // unit length

  double signedDistance(const Eigen::Vector3d& p) const { return normal.dot(p - point); }
  Eigen::Vector3d reflect(const Eigen::Vector3d& p) const { return p - 2.0 * signedDistance(p) * normal; }
  // The reflection as a linear part and a translation: x' = L x + t.
  Eigen::Matrix3d reflectionLinear() const { return Eigen::Matrix3d::Identity() - 2.0 * normal * normal.transpose(); }
  Eigen::Vector3d reflectionTranslation() const { return 2.0 * normal.dot(point) * normal; }

  bool operator==(const Plane&) const = default;
};

}  // namespace calvaria
