#include "calvaria/planning/compare/icp_alignment.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <vector>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/common/parallel_for.hpp"
#include "calvaria/planning/geometry/point_to_plane_step.hpp"

namespace calvaria {
namespace {

void checkIcpOptions(const IcpOptions& o) {
  if (!(o.trimmedShare >= 0.1 && o.trimmedShare <= 1.0)) throw Error(fmt::format("the ICP's trimmed share must lie in 0.1–1, got {}", o.trimmedShare));
  if (o.maxIterations < 1) throw Error("ICP needs at least one iteration");
  if (!(o.convergedMm > 0.0) || !(o.overlapMm > 0.0) || o.maxPoints < 3 || !(o.farthestPairMm >= 0.0))
    throw Error("the ICP's tolerances must be positive");
}

// A small rigid step about A's centre: its rotation vector and the centre's shift, comparable in mm
// (the rotation by how far it moves A's farthest point).
struct Twist {
  Eigen::Vector3d rotation = Eigen::Vector3d::Zero(), shift = Eigen::Vector3d::Zero();
  double reach = 1.0;
  Eigen::Matrix<double, 6, 1> inMm() const {
    Eigen::Matrix<double, 6, 1> v;
    v << rotation * reach, shift;
    return v;
  }
  double reachMm() const { return shift.norm() + rotation.norm() * reach; }
  bool alongOf(const Twist& earlier) const {
    const double a = inMm().norm(), b = earlier.inMm().norm();
    return a > 0.0 && b > 0.0 && inMm().dot(earlier.inMm()) > 0.95 * a * b;
  }
  Twist scaled(double factor) const { return {rotation * factor, shift * factor, reach}; }
  RigidMotion motion(const Eigen::Vector3d& centre) const {
    const double angle = rotation.norm();
    const Eigen::Matrix3d R = angle > 0.0 ? Eigen::AngleAxisd(angle, rotation / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
    return {R, centre + shift - R * centre};
  }
};

Twist twistOf(const RigidMotion& step, const Eigen::Vector3d& centre, double reach) {
  const Eigen::AngleAxisd angleAxis(step.rotation);
  return {angleAxis.axis() * angleAxis.angle(), step.apply(centre) - centre, reach};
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
  // What a step lowers: the kept pairs' mean squared distance, each capped at the farthest pair that
  // steers, so that pairs leaving or joining do not make it jump.
  const auto cost = [&] {
    for (std::size_t i = 0; i < n; ++i) distances[i] = partners[i].distance;
    const double cap = options.farthestPairMm > 0.0 ? options.farthestPairMm : std::numeric_limits<double>::infinity();
    double sum = 0.0;
    for (const std::size_t k : detail::nearestPairs(distances, kept)) sum += std::min(distances[k], cap) * std::min(distances[k], cap);
    return sum / double(kept);
  };
  double lastStepMm = 0.0;
  double currentCost = options.accelerate ? cost() : 0.0;
  Twist lastTwist;
  double leap = 2.0;
  int alongCount = 0;  // steps in a row along the same direction
  while (true) {
    if (iterations == options.maxIterations)
      throw Error(fmt::format("ICP did not converge in {} iteration{}: its last step still moved A by {:.4f} mm", options.maxIterations,
                              options.maxIterations == 1 ? "" : "s", lastStepMm));
    ++iterations;
    for (std::size_t i = 0; i < n; ++i) distances[i] = partners[i].distance;
    std::vector<std::size_t> order = detail::nearestPairs(distances, kept);
    if (options.farthestPairMm > 0.0) {
      std::erase_if(order, [&](std::size_t i) { return distances[i] > options.farthestPairMm; });
      if (order.size() < 3) throw Error(fmt::format("ICP lost its pairs: fewer than 3 of A's points lie within {:g} mm of B", options.farthestPairMm));
    }
    const std::size_t steering = order.size();
    Eigen::MatrixX3d from(static_cast<Eigen::Index>(steering), 3), to(static_cast<Eigen::Index>(steering), 3),
        normals(static_cast<Eigen::Index>(steering), 3);
    for (std::size_t k = 0; k < steering; ++k) {
      const auto row = static_cast<Eigen::Index>(k);
      from.row(row) = current.row(static_cast<Eigen::Index>(order[k]));
      to.row(row) = partners[order[k]].point.transpose();
      normals.row(row) = partners[order[k]].normal.transpose();
    }
    const auto [R, t] = detail::pointToPlaneStep(from, to, normals);
    const RigidMotion step{R, t};
    const Eigen::Vector3d centre = result.motion.apply(centroid.transpose());
    const Twist twist = twistOf(step, centre, reach);
    lastStepMm = twist.reachMm();
    alongCount = twist.alongOf(lastTwist) ? alongCount + 1 : 0;
    lastTwist = twist;
    if (lastStepMm <= options.convergedMm) {
      result.motion = result.motion.then(step);
      current = moved(source, result.motion);
      pairUp();
      break;
    }
    // A valley that the steps creep along (a shell sliding over a shell, held by its rim alone): a
    // longer leap the same way, kept only where it lowers the cost (Besl and McKay's acceleration).
    bool leapt = false;
    if (options.accelerate && alongCount >= 2) {
      const RigidMotion tried = result.motion.then(twist.scaled(leap).motion(centre));
      current = moved(source, tried);
      pairUp();
      const double triedCost = cost();
      if (triedCost < currentCost) {
        result.motion = tried;
        currentCost = triedCost;
        leap = std::min(2.0 * leap, 64.0);
        leapt = true;
      } else {
        leap = 2.0;
        alongCount = 0;
      }
    }
    if (!leapt) {
      result.motion = result.motion.then(step);
      current = moved(source, result.motion);
      pairUp();
      if (options.accelerate) currentCost = cost();
    }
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
