#include "calvaria/planning/compare/icp_alignment.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <vector>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/common/parallel_for.hpp"
#include "calvaria/planning/geometry/point_to_plane_step.hpp"

namespace calvaria {
namespace {

void checkIcpOptions(const IcpOptions& o) {
  if (!(o.trimmedShare >= 0.1 && o.trimmedShare <= 1.0)) throw Error(fmt::format("the ICP's trimmed share must lie in 0.1–1, got {}", o.trimmedShare));
  if (o.maxIterations < 1) throw Error("ICP needs at least one iteration");
  if (!(o.convergedMm > 0.0) || !(o.overlapMm > 0.0) || o.maxPoints < 3) throw Error("the ICP's tolerances must be positive");
}

// Above twice this many points, ICP converges on this many first.
constexpr std::size_t kCoarseIcpPoints = 50000;

// At most `count` of the rows, evenly spread over A (its rows are in the order the file gave them).
Eigen::MatrixX3d evenlyPicked(const Eigen::MatrixX3d& points, std::size_t count) {
  const auto n = static_cast<std::size_t>(points.rows());
  if (n <= count) return points;
  Eigen::MatrixX3d picked(static_cast<Eigen::Index>(count), 3);
  for (std::size_t k = 0; k < count; ++k) picked.row(static_cast<Eigen::Index>(k)) = points.row(static_cast<Eigen::Index>(k * n / count));
  return picked;
}

// ICP to convergence on `source` from `start`: the steps of alignByIcp, its overlap check first when
// asked. `iterations` counts on from what an earlier stage used.
IcpResult converge(const Eigen::MatrixX3d& source, const DistanceTarget& b, const RigidMotion& start, const IcpOptions& options,
                   bool checkOverlap, int& iterations) {
  const auto n = static_cast<std::size_t>(source.rows());
  // How far a rotation moves A's points at most: their distance from their centroid.
  const Eigen::RowVector3d centroid = source.colwise().mean();
  const double reach = (source.rowwise() - centroid).rowwise().norm().maxCoeff();

  std::vector<NearestOnSurface> partners(n);
  Eigen::MatrixX3d current = moved(source, start);
  const auto pairUp = [&] {
    detail::parallelFor(n, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) partners[i] = b.nearest(current.row(static_cast<Eigen::Index>(i)).transpose());
    });
  };

  IcpResult result;
  result.motion = start;
  pairUp();
  if (checkOverlap) {
    const auto overlapping = std::count_if(partners.begin(), partners.end(), [&](const NearestOnSurface& p) { return p.distance <= options.overlapMm; });
    const double share = double(overlapping) / double(n);
    if (share < options.smallestOverlapShare)
      throw Error(fmt::format("A and B do not overlap: {:.0f} % of A's points lie within {:g} mm of B at the start (at least {:.0f} % needed); "
                              "give landmarks to place A near B first",
                              100.0 * share, options.overlapMm, 100.0 * options.smallestOverlapShare));
  }

  const std::size_t kept = std::clamp<std::size_t>(static_cast<std::size_t>(std::llround(options.trimmedShare * double(n))), 3, n);
  std::vector<double> distances(n);
  double lastStepMm = 0.0;
  while (true) {
    if (iterations == options.maxIterations)
      throw Error(fmt::format("ICP did not converge in {} iteration{}: its last step still moved A by {:.4f} mm", options.maxIterations,
                              options.maxIterations == 1 ? "" : "s", lastStepMm));
    ++iterations;
    for (std::size_t i = 0; i < n; ++i) distances[i] = partners[i].distance;
    const std::vector<std::size_t> order = detail::nearestPairs(distances, kept);
    Eigen::MatrixX3d from(static_cast<Eigen::Index>(kept), 3), to(static_cast<Eigen::Index>(kept), 3), normals(static_cast<Eigen::Index>(kept), 3);
    for (std::size_t k = 0; k < kept; ++k) {
      const auto row = static_cast<Eigen::Index>(k);
      from.row(row) = current.row(static_cast<Eigen::Index>(order[k]));
      to.row(row) = partners[order[k]].point.transpose();
      normals.row(row) = partners[order[k]].normal.transpose();
    }
    const auto [R, t] = detail::pointToPlaneStep(from, to, normals);
    const RigidMotion step{R, t};
    result.motion = result.motion.then(step);
    current = moved(source, result.motion);
    pairUp();
    // The largest move of any point of A in this step: its centroid's, plus the rotation's reach.
    const Eigen::Vector3d centre = result.motion.apply(centroid.transpose());
    const Eigen::Vector3d before = step.inverse().apply(centre);
    lastStepMm = (centre - before).norm() + Eigen::AngleAxisd(R).angle() * reach;
    if (lastStepMm <= options.convergedMm) break;
  }
  for (std::size_t i = 0; i < n; ++i) distances[i] = partners[i].distance;
  double sum = 0.0;
  for (const std::size_t k : detail::nearestPairs(distances, kept)) sum += distances[k] * distances[k];
  result.rmsMm = std::sqrt(sum / double(kept));
  result.iterations = iterations;
  return result;
}

}  // namespace

IcpResult alignByIcp(const Eigen::MatrixX3d& pointsOfA, const DistanceTarget& b, const RigidMotion& start, const IcpOptions& options) {
  checkIcpOptions(options);
  if (pointsOfA.rows() < 3) throw Error("ICP needs at least 3 points on A");
  const Eigen::MatrixX3d source = evenlyPicked(pointsOfA, options.maxPoints);
  // Many points converge first on a share of them, evenly picked; the last steps, on all, then only
  // polish (each step over all of them costs a search per point).
  int iterations = 0;
  RigidMotion from = start;
  const bool coarseFirst = static_cast<std::size_t>(source.rows()) > 2 * kCoarseIcpPoints;
  if (coarseFirst) from = converge(evenlyPicked(source, kCoarseIcpPoints), b, start, options, true, iterations).motion;
  return converge(source, b, from, options, !coarseFirst, iterations);
}

}  // namespace calvaria
