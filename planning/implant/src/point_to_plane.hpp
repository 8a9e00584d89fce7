#pragma once
// Internal: one trimmed point-to-plane ICP step onto sampled points, shared by the symmetry plane and
// reference fits.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "calvaria/planning/common/parallel_for.hpp"
#include "calvaria/planning/geometry/point_to_plane_step.hpp"
#include "calvaria/planning/spatial/point_index.hpp"

namespace calvaria::detail {

struct TrimmedStep {
  Eigen::Matrix3d rotation;
  Eigen::Vector3d translation;
  double rms;  // mm, point-to-plane over the pairs that were kept
};

// One ICP step from `source` onto the surface sampled by `targets` (with `targetNormals`): each source
// point is paired with its closest target, the worst pairs by distance are left out so that only the
// best `inlierFraction` steer (a defect or an asymmetric fragment does not), and the motion is solved
// point-to-plane.
inline TrimmedStep trimmedPointToPlaneStep(const Eigen::MatrixX3d& source, const PointIndex& index,
                                           const Eigen::MatrixX3d& targets, const Eigen::MatrixX3d& targetNormals,
                                           double inlierFraction) {
  const auto n = static_cast<std::size_t>(source.rows());
  std::vector<double> distances(n);
  std::vector<Eigen::Index> partner(n);
  // The searches are most of an ICP step: a large step shares them among the cores.
  parallelFor(
      n,
      [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
          const auto [closest, squared] = index.closest(source.row(static_cast<Eigen::Index>(i)).transpose());
          partner[i] = closest;
          distances[i] = squared;
        }
      },
      500);
  const std::size_t inliers = std::clamp<std::size_t>(static_cast<std::size_t>(inlierFraction * double(n)), 3, n);
  const std::vector<std::size_t> order = nearestPairs(distances, inliers);
  Eigen::MatrixX3d from(static_cast<Eigen::Index>(inliers), 3), to(static_cast<Eigen::Index>(inliers), 3),
      normals(static_cast<Eigen::Index>(inliers), 3);
  double sum = 0.0;
  for (std::size_t k = 0; k < inliers; ++k) {
    const auto row = static_cast<Eigen::Index>(k);
    from.row(row) = source.row(static_cast<Eigen::Index>(order[k]));
    to.row(row) = targets.row(partner[order[k]]);
    normals.row(row) = targetNormals.row(partner[order[k]]);
    const double along = (from.row(row) - to.row(row)).dot(normals.row(row));
    sum += along * along;
  }
  const auto [R, t] = pointToPlaneStep(from, to, normals);
  return {R, t, std::sqrt(sum / double(inliers))};
}

}  // namespace calvaria::detail
