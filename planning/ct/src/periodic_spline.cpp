#include "calvaria/planning/ct/periodic_spline.hpp"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "calvaria/planning/common/error.hpp"

namespace calvaria {

namespace {

// The uniform cubic B-spline's four weights at local parameter u in [0, 1), for control points
// i − 1, i, i + 1, i + 2 of the span i.
std::array<double, 4> basis(double u) {
  const double u2 = u * u, u3 = u2 * u;
  return {(1 - u) * (1 - u) * (1 - u) / 6.0, (3 * u3 - 6 * u2 + 4) / 6.0, (-3 * u3 + 3 * u2 + 3 * u + 1) / 6.0, u3 / 6.0};
}

struct Span {
  int first;  // index of control point i − 1 (unwrapped)
  std::array<double, 4> weights;
};

Span spanAt(double t, int controls) {
  double wrapped = t - std::floor(t);
  const double scaled = wrapped * controls;
  int span = std::min(static_cast<int>(scaled), controls - 1);
  return {span - 1, basis(scaled - span)};
}

int wrap(int index, int count) { return ((index % count) + count) % count; }

struct Fitted {
  std::vector<Eigen::Vector2d> control;
  double maximum = 0.0, mean = 0.0;
};

Fitted fitWith(const std::vector<Eigen::Vector2d>& points, const std::vector<double>& parameters, int controls,
               double carry) {
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(controls, 2);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Span span = spanAt(parameters[i], controls);
    for (int a = 0; a < 4; ++a) {
      const int ra = wrap(span.first + a, controls);
      rhs.row(ra) += span.weights[static_cast<std::size_t>(a)] * points[i].transpose();
      for (int b = 0; b < 4; ++b)
        entries.emplace_back(ra, wrap(span.first + b, controls),
                             span.weights[static_cast<std::size_t>(a)] * span.weights[static_cast<std::size_t>(b)]);
    }
  }
  static constexpr std::array<double, 4> kThirdDifference{-1.0, 3.0, -3.0, 1.0};
  for (int j = 0; j < controls; ++j)
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b)
        entries.emplace_back(wrap(j + a, controls), wrap(j + b, controls),
                             carry * kThirdDifference[static_cast<std::size_t>(a)] * kThirdDifference[static_cast<std::size_t>(b)]);
  Eigen::SparseMatrix<double> normal(controls, controls);
  normal.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(normal);
  if (solver.info() != Eigen::Success) throw Error("the contour's spline could not be fitted: its points do not determine it");
  const Eigen::MatrixX2d solution = solver.solve(rhs);
  Fitted fitted;
  fitted.control.reserve(static_cast<std::size_t>(controls));
  for (int j = 0; j < controls; ++j) fitted.control.emplace_back(solution.row(j).transpose());
  const PeriodicSpline spline(fitted.control);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double deviation = (spline.at(parameters[i]) - points[i]).norm();
    fitted.maximum = std::max(fitted.maximum, deviation);
    fitted.mean += deviation;
  }
  fitted.mean /= static_cast<double>(points.size());
  return fitted;
}

}  // namespace

Eigen::Vector2d PeriodicSpline::at(double t) const {
  const int controls = static_cast<int>(control_.size());
  const Span span = spanAt(t, controls);
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  for (int a = 0; a < 4; ++a) p += span.weights[static_cast<std::size_t>(a)] * control_[static_cast<std::size_t>(wrap(span.first + a, controls))];
  return p;
}

double PeriodicSpline::nearestParameter(const Eigen::Vector2d& p) const {
  const int dense = 64 * static_cast<int>(control_.size());
  double best = 0.0, bestDistance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < dense; ++i) {
    const double t = static_cast<double>(i) / dense;
    const double d = (at(t) - p).squaredNorm();
    if (d < bestDistance) bestDistance = d, best = t;
  }
  return best;
}

std::vector<Eigen::Vector2d> PeriodicSpline::sampleEvenly(int count, double start) const {
  const int dense = std::max(64, 16 * static_cast<int>(control_.size()));
  std::vector<Eigen::Vector2d> curve(static_cast<std::size_t>(dense) + 1);
  std::vector<double> length(curve.size(), 0.0);
  for (int i = 0; i <= dense; ++i) {
    curve[static_cast<std::size_t>(i)] = at(start + static_cast<double>(i) / dense);
    if (i > 0) length[static_cast<std::size_t>(i)] = length[static_cast<std::size_t>(i - 1)] + (curve[static_cast<std::size_t>(i)] - curve[static_cast<std::size_t>(i - 1)]).norm();
  }
  std::vector<Eigen::Vector2d> samples;
  samples.reserve(static_cast<std::size_t>(count));
  std::size_t segment = 0;
  for (int k = 0; k < count; ++k) {
    const double s = length.back() * k / count;
    while (segment + 1 < length.size() - 1 && length[segment + 1] < s) ++segment;
    const double span = length[segment + 1] - length[segment];
    const double f = span > 0.0 ? (s - length[segment]) / span : 0.0;
    samples.push_back(curve[segment] + f * (curve[segment + 1] - curve[segment]));
  }
  return samples;
}

PeriodicSplineFit fitPeriodicSpline(const std::vector<Eigen::Vector2d>& points, const PeriodicSplineOptions& options) {
  if (!(options.maximumDeviationMm > 0.0) || !std::isfinite(options.maximumDeviationMm))
    throw Error("the spline accuracy must be above 0 mm");
  if (points.size() < 4) throw Error("a closed spline needs at least 4 contour points");
  for (const Eigen::Vector2d& p : points)
    if (!p.allFinite()) throw Error("a contour point is not a finite number");
  std::vector<double> parameters(points.size(), 0.0);
  double total = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    parameters[i] = total;
    total += (points[(i + 1) % points.size()] - points[i]).norm();
  }
  if (!(total > 0.0)) throw Error("the contour's points all coincide");
  for (double& t : parameters) t /= total;

  PeriodicSplineFit fit;
  fit.imposedMm = std::min(options.maximumDeviationMm, options.shortContourFraction * total);
  // The fewest control points that meet the accuracy: doubling until one does, then bisection.
  const int most = std::max(8, static_cast<int>(points.size()));
  int failing = 3, meeting = -1;
  Fitted best;
  for (int controls = 8;; controls = std::min(most, 2 * controls)) {
    Fitted fitted = fitWith(points, parameters, controls, options.curvatureCarry);
    if (fitted.maximum <= fit.imposedMm) {
      meeting = controls;
      best = std::move(fitted);
      break;
    }
    failing = controls;
    if (controls == most) {
      best = std::move(fitted);
      break;
    }
  }
  while (meeting > 0 && meeting - failing > 1) {
    const int middle = (failing + meeting) / 2;
    Fitted fitted = fitWith(points, parameters, middle, options.curvatureCarry);
    if (fitted.maximum <= fit.imposedMm) {
      meeting = middle;
      best = std::move(fitted);
    } else {
      failing = middle;
    }
  }
  fit.spline = PeriodicSpline(std::move(best.control));
  fit.obtainedMm = best.maximum;
  fit.meanDeviationMm = best.mean;
  fit.met = meeting > 0;
  return fit;
}

}  // namespace calvaria
