#include "calvaria/planning/geometry/plane_fit.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>

namespace calvaria {

std::optional<Plane> planeThroughPoints(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d cross = (b - a).cross(c - a);
  const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
  // Twice the area over the longest side is the smallest height.
  if (!cross.allFinite() || longest <= 0.0 || cross.norm() / longest < 0.1) return std::nullopt;
  return Plane{(a + b + c) / 3.0, cross.normalized()};
}

std::optional<PerpendicularPlaneFit> fitPerpendicularPlane(std::span<const Eigen::Vector3d> points,
                                                           std::span<const Eigen::Vector3d> normals) {
  if (points.size() < 2 || normals.size() != points.size()) return std::nullopt;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero(), meanNormal = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < points.size(); ++k) centre += points[k], meanNormal += normals[k];
  centre /= double(points.size());
  if (!centre.allFinite() || meanNormal.norm() < 1e-6 * double(points.size())) return std::nullopt;
  const Eigen::Vector3d m = meanNormal.normalized();
  // The plane's normal lies in the plane perpendicular to m: n = cos θ u + sin θ v. Least squares
  // over θ is the smaller eigenvector of the points' scatter seen in (u, v).
  const Eigen::Vector3d u = m.unitOrthogonal(), v = m.cross(u);
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector2d q((p - centre).dot(u), (p - centre).dot(v));
    scatter += q * q.transpose();
  }
  if (scatter.trace() < 1e-12) return std::nullopt;  // every point on one spot
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(scatter);
  const Eigen::Vector2d along = eigen.eigenvectors().col(0);  // smallest eigenvalue first
  PerpendicularPlaneFit fit;
  fit.plane = Plane{centre, (along.x() * u + along.y() * v).normalized()};
  fit.rmsDistanceMm = std::sqrt(std::max(0.0, eigen.eigenvalues()(0)) / double(points.size()));
  return fit;
}

}  // namespace calvaria
