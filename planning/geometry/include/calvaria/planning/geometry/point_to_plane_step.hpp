#pragma once
// One linearised point-to-plane ICP step: the implant's symmetry and reference fits and the surface
// comparison's alignment all solve it.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <numeric>
#include <utility>
#include <vector>

namespace calvaria::detail {

// The rigid motion (R, t) that best moves `from` onto the tangent planes of its partners, to first
// order in the rotation (point-to-plane ICP): it slides along symmetric surfaces instead of sticking.
inline std::pair<Eigen::Matrix3d, Eigen::Vector3d> pointToPlaneStep(const Eigen::MatrixX3d& from, const Eigen::MatrixX3d& to,
                                                             const Eigen::MatrixX3d& normals) {
  const Eigen::RowVector3d centre = from.colwise().mean();  // solve about the centroid for conditioning
  Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
  for (Eigen::Index i = 0; i < from.rows(); ++i) {
    const Eigen::Vector3d p = (from.row(i) - centre).transpose(), q = (to.row(i) - centre).transpose();
    const Eigen::Vector3d n = normals.row(i).transpose();
    Eigen::Matrix<double, 6, 1> J;
    J << p.cross(n), n;
    H += J * J.transpose();
    g += J * n.dot(q - p);
  }
  const Eigen::Matrix<double, 6, 1> x = H.ldlt().solve(g);
  const Eigen::Vector3d omega = x.head<3>();
  const Eigen::Matrix3d R = omega.norm() > 0 ? Eigen::AngleAxisd(omega.norm(), omega.normalized()).toRotationMatrix()
                                             : Eigen::Matrix3d::Identity();
  // x' = R (x - c) + c + t
  const Eigen::Vector3d t = x.tail<3>() + centre.transpose() - R * centre.transpose();
  return {R, t};
}

// The pairs a trimmed step keeps: the indices of the `kept` smallest `distances` (in no particular
// order), so that the worst pairs (where B lacks A's bone, a defect, stray points) do not steer.
inline std::vector<std::size_t> nearestPairs(const std::vector<double>& distances, std::size_t kept) {
  std::vector<std::size_t> order(distances.size());
  std::iota(order.begin(), order.end(), 0);
  if (kept > 0 && kept <= order.size())
    std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(kept - 1), order.end(),
                     [&](std::size_t a, std::size_t b) { return distances[a] < distances[b]; });
  order.resize(std::min(kept, order.size()));
  return order;
}

}  // namespace calvaria::detail
