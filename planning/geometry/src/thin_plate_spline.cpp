#include "calvaria/planning/geometry/thin_plate_spline.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "calvaria/planning/common/error.hpp"

namespace calvaria {
namespace {

double kernel(double r) { return r < 1e-12 ? 0.0 : r * r * std::log(r); }

}  // namespace

ThinPlateSpline::ThinPlateSpline(const std::vector<Eigen::Vector2d>& points, const std::vector<double>& values, double smoothing,
                                 std::size_t maxCentres) {
  if (points.size() != values.size()) throw Error("thin-plate spline: as many heights as points are needed");
  if (points.size() < 3) throw Error("thin-plate spline: at least 3 points are needed");
  const std::size_t stride = std::max<std::size_t>(1, (points.size() + maxCentres - 1) / maxCentres);
  std::vector<double> heights;
  for (std::size_t i = 0; i < points.size(); i += stride) {
    centres_.push_back(points[i]);
    heights.push_back(values[i]);
  }
  const Eigen::Index n = static_cast<Eigen::Index>(centres_.size());
  Eigen::MatrixXd system = Eigen::MatrixXd::Zero(n + 3, n + 3);
  Eigen::VectorXd right = Eigen::VectorXd::Zero(n + 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector2d& p = centres_[static_cast<std::size_t>(i)];
    for (Eigen::Index j = 0; j < n; ++j) system(i, j) = kernel((p - centres_[static_cast<std::size_t>(j)]).norm());
    system(i, i) += smoothing;
    system.block<1, 3>(i, n) << 1.0, p.x(), p.y();
    system.block<3, 1>(n, i) << 1.0, p.x(), p.y();
    right(i) = heights[static_cast<std::size_t>(i)];
  }
  // The affine part needs the centres to span the plane.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : centres_) mean += p / static_cast<double>(n);
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& p : centres_) scatter += (p - mean) * (p - mean).transpose();
  if (scatter.determinant() <= 1e-9 * std::max(1.0, scatter.trace() * scatter.trace()))
    throw Error("thin-plate spline: the points lie on a line");
  weights_ = system.partialPivLu().solve(right);
}

double ThinPlateSpline::operator()(const Eigen::Vector2d& q) const {
  const Eigen::Index n = static_cast<Eigen::Index>(centres_.size());
  double z = weights_(n) + weights_(n + 1) * q.x() + weights_(n + 2) * q.y();
  for (Eigen::Index i = 0; i < n; ++i) z += weights_(i) * kernel((q - centres_[static_cast<std::size_t>(i)]).norm());
  return z;
}

}  // namespace calvaria
