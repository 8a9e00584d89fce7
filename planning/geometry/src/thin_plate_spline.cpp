#include "calvaria/planning/geometry/thin_plate_spline.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>

#include "calvaria/planning/common/error.hpp"

namespace calvaria {
namespace {

double kernel(double r) { return r < 1e-12 ? 0.0 : r * r * std::log(r); }

void requireSpread(const std::vector<Eigen::Vector2d>& centres) {
  // The affine part needs the centres to span the plane.
  const double n = static_cast<double>(centres.size());
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : centres) mean += p / n;
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& p : centres) scatter += (p - mean) * (p - mean).transpose();
  if (scatter.determinant() <= 1e-9 * std::max(1.0, scatter.trace() * scatter.trace()))
    throw Error("thin-plate spline: the points lie on a line");
}

Eigen::MatrixXd kernelMatrix(const std::vector<Eigen::Vector2d>& centres) {
  const Eigen::Index n = static_cast<Eigen::Index>(centres.size());
  Eigen::MatrixXd k(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j <= i; ++j) k(i, j) = k(j, i) = kernel((centres[std::size_t(i)] - centres[std::size_t(j)]).norm());
  return k;
}

// The fit in the basis where the smoothing acts alone: with P = Q [R; 0] and Q2 the columns of Q
// orthogonal to the affine functions, Q2ᵀ K Q2 = U D Uᵀ. Then for any s the residual z − ẑ is
// s Q2 U (D + s)⁻¹ b with b = Uᵀ Q2ᵀ z, and tr(I − A) = Σ s / (dᵢ + s): the score of every s costs
// O(n) once the decomposition (O(n³)) is made. Weights enter as W^½ on both sides (K → W^½ K W^½,
// P → W^½ P, z → W^½ z), which makes the weighted fit the unweighted one; the trace is unchanged.
struct SmoothingBasis {
  Eigen::MatrixXd q2u;  // Q2 U: n × (n − 3), orthonormal columns
  Eigen::VectorXd d, b;

  SmoothingBasis(const std::vector<Eigen::Vector2d>& centres, const std::vector<double>& heights, const std::vector<double>& weights) {
    const Eigen::Index n = static_cast<Eigen::Index>(centres.size());
    const Eigen::VectorXd root = Eigen::Map<const Eigen::VectorXd>(weights.data(), n).cwiseSqrt();
    Eigen::MatrixXd p(n, 3);
    for (Eigen::Index i = 0; i < n; ++i) p.row(i) << 1.0, centres[std::size_t(i)].x(), centres[std::size_t(i)].y();
    p = root.asDiagonal() * p;
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(p);
    const Eigen::MatrixXd q = qr.householderQ();
    const Eigen::MatrixXd q2 = q.rightCols(n - 3);
    const Eigen::MatrixXd kernel = root.asDiagonal() * kernelMatrix(centres) * root.asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(q2.transpose() * kernel * q2);
    q2u = q2 * eigen.eigenvectors();
    d = eigen.eigenvalues();
    b = q2u.transpose() * root.cwiseProduct(Eigen::Map<const Eigen::VectorXd>(heights.data(), n));
  }

  CrossValidationScore score(double s) const {
    double residual = 0.0, trace = 0.0;
    for (Eigen::Index i = 0; i < d.size(); ++i) {
      const double shrink = s / (d(i) + s);
      residual += shrink * shrink * b(i) * b(i);
      trace += shrink;
    }
    const double n = static_cast<double>(q2u.rows());
    if (trace <= 0.0) return {std::numeric_limits<double>::infinity(), 0.0};
    return {n * residual / (trace * trace), trace};
  }
};

// The s that minimises V over the decomposition's scale: a grid in log s from far below the smallest
// eigenvalue to far above the largest, then golden-section search between the best point's neighbours.
double smoothingByCrossValidation(const SmoothingBasis& basis) {
  const double largest = std::max(basis.d.cwiseAbs().maxCoeff(), 1e-12);
  const double low = std::log(largest * 1e-12), high = std::log(largest * 1e3);
  constexpr int kSteps = 90;
  const auto at = [&](double logS) { return basis.score(std::exp(logS)).score; };
  int best = 0;
  double bestScore = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= kSteps; ++k) {
    const double v = at(low + (high - low) * k / kSteps);
    if (v < bestScore) bestScore = v, best = k;
  }
  double a = low + (high - low) * std::max(best - 1, 0) / kSteps, c = low + (high - low) * std::min(best + 1, kSteps) / kSteps;
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = c - ratio * (c - a), x2 = a + ratio * (c - a), v1 = at(x1), v2 = at(x2);
  for (int iteration = 0; iteration < 60 && c - a > 1e-6; ++iteration) {
    if (v1 < v2) c = x2, x2 = x1, v2 = v1, x1 = c - ratio * (c - a), v1 = at(x1);
    else a = x1, x1 = x2, v1 = v2, x2 = a + ratio * (c - a), v2 = at(x2);
  }
  return std::exp(0.5 * (a + c));
}

std::vector<double> pickCentres(const std::vector<Eigen::Vector2d>& points, const std::vector<double>& values, std::size_t maxCentres,
                                std::size_t minimum, std::vector<Eigen::Vector2d>& centres, const std::vector<double>& weights,
                                std::vector<double>& centreWeights) {
  if (points.size() != values.size()) throw Error("thin-plate spline: as many heights as points are needed");
  if (!weights.empty() && weights.size() != points.size()) throw Error("thin-plate spline: as many weights as points are needed");
  for (const double w : weights)
    if (!std::isfinite(w) || w <= 0.0) throw Error("thin-plate spline: a weight is not a positive number");
  if (points.size() < minimum) throw Error("thin-plate spline: at least " + std::to_string(minimum) + " points are needed");
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite() || !std::isfinite(values[i])) throw Error("thin-plate spline: a point or height is not finite");
  const std::size_t stride = std::max<std::size_t>(1, (points.size() + maxCentres - 1) / std::max<std::size_t>(maxCentres, 1));
  std::vector<double> heights;
  for (std::size_t i = 0; i < points.size(); i += stride) {
    centres.push_back(points[i]);
    heights.push_back(values[i]);
    centreWeights.push_back(weights.empty() ? 1.0 : weights[i]);
  }
  requireSpread(centres);
  return heights;
}

}  // namespace

ThinPlateSpline::ThinPlateSpline(const std::vector<Eigen::Vector2d>& points, const std::vector<double>& values, double smoothing,
                                 std::size_t maxCentres, const std::vector<double>& weights) {
  if (!std::isfinite(smoothing) || smoothing < 0.0) throw Error("thin-plate spline: the smoothing must be 0 or more");
  fit(pickCentres(points, values, maxCentres, 3, centres_, weights, centreWeights_), smoothing);
}

ThinPlateSpline ThinPlateSpline::fittedByCrossValidation(const std::vector<Eigen::Vector2d>& points, const std::vector<double>& values,
                                                         std::size_t maxCentres, const std::vector<double>& weights) {
  ThinPlateSpline spline;
  const std::vector<double> heights = pickCentres(points, values, maxCentres, 4, spline.centres_, weights, spline.centreWeights_);
  const SmoothingBasis basis(spline.centres_, heights, spline.centreWeights_);
  const double smoothing = smoothingByCrossValidation(basis);
  spline.fit(heights, smoothing);
  spline.degreesOfFreedom_ = static_cast<double>(spline.centres_.size()) - basis.score(smoothing).residualTrace;
  return spline;
}

void ThinPlateSpline::fit(const std::vector<double>& heights, double smoothing) {
  const Eigen::Index n = static_cast<Eigen::Index>(centres_.size());
  Eigen::MatrixXd system = Eigen::MatrixXd::Zero(n + 3, n + 3);
  Eigen::VectorXd right = Eigen::VectorXd::Zero(n + 3);
  system.topLeftCorner(n, n) = kernelMatrix(centres_);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector2d& p = centres_[static_cast<std::size_t>(i)];
    system(i, i) += smoothing / centreWeights_[static_cast<std::size_t>(i)];
    system.block<1, 3>(i, n) << 1.0, p.x(), p.y();
    system.block<3, 1>(n, i) << 1.0, p.x(), p.y();
    right(i) = heights[static_cast<std::size_t>(i)];
  }
  coefficients_ = system.partialPivLu().solve(right);
  smoothing_ = smoothing;
  // z − ẑ = s W⁻¹ w at the centres; tr A = n − tr(I − A).
  double squared = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) squared += std::pow(smoothing * coefficients_(i) / centreWeights_[static_cast<std::size_t>(i)], 2);
  residualRms_ = std::sqrt(squared / static_cast<double>(n));
  degreesOfFreedom_ = smoothing == 0.0 ? static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
}

double ThinPlateSpline::operator()(const Eigen::Vector2d& q) const {
  const Eigen::Index n = static_cast<Eigen::Index>(centres_.size());
  double z = coefficients_(n) + coefficients_(n + 1) * q.x() + coefficients_(n + 2) * q.y();
  for (Eigen::Index i = 0; i < n; ++i) z += coefficients_(i) * kernel((q - centres_[static_cast<std::size_t>(i)]).norm());
  return z;
}

Eigen::Vector2d ThinPlateSpline::gradient(const Eigen::Vector2d& q) const {
  // d/dx of r² log r = (2 log r + 1) (x − xᵢ).
  const Eigen::Index n = static_cast<Eigen::Index>(centres_.size());
  Eigen::Vector2d g(coefficients_(n + 1), coefficients_(n + 2));
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector2d offset = q - centres_[static_cast<std::size_t>(i)];
    const double r = offset.norm();
    if (r > 1e-12) g += coefficients_(i) * (2.0 * std::log(r) + 1.0) * offset;
  }
  return g;
}

CrossValidationScore crossValidationScore(const std::vector<Eigen::Vector2d>& points, const std::vector<double>& values, double smoothing,
                                          const std::vector<double>& weights) {
  std::vector<Eigen::Vector2d> centres;
  std::vector<double> centreWeights;
  const std::vector<double> heights = pickCentres(points, values, points.size(), 4, centres, weights, centreWeights);
  return SmoothingBasis(centres, heights, centreWeights).score(smoothing);
}

}  // namespace calvaria
