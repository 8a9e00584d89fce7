#pragma once
// A smoothing thin-plate spline z = f(x, y): the surface of least bending energy that passes near
// scattered heights. It carries the bone around a defect smoothly across the hole, with the slopes
// the bone has at the border, and it is the shape of a cranioplasty plate (paper 002, 2.2.2).
//
// The fit solves (K + s I) w + P a = z, Pᵀ w = 0, with K the kernel r² log r between the centres and
// P = [1 x y]: s = 0 interpolates, a larger s smooths. The smoothing can be chosen by generalised
// cross-validation (Wahba): the s that minimises V(s) = n ‖z − ẑ(s)‖² / tr(I − A(s))², an estimate
// of the prediction error from the data alone (A(s) takes the heights to the fitted ones).
//
// Heights can be weighted: weight ωᵢ counts height i ωᵢ times (its smoothing is s / ωᵢ, its share of
// the score ωᵢ (zᵢ − ẑᵢ)²). A plate weighs the measured bone above the reconstructed defect, so that
// it lies on the bone and the smoothing goes to the guess.

#include <Eigen/Core>
#include <vector>

namespace calvaria {

class ThinPlateSpline {
 public:
  // Fits heights `values` at `points`. `smoothing` (mm², added to the kernel's diagonal) trades
  // closeness for smoothness: 0 interpolates. At most `maxCentres` of the points, evenly picked,
  // carry the spline. `weights`: none, or one (> 0) per point. Throws Error for fewer than 3 points,
  // points on a line, or weights that are not positive.
  ThinPlateSpline(const std::vector<Eigen::Vector2d>& points, const std::vector<double>& values, double smoothing,
                  std::size_t maxCentres = 400, const std::vector<double>& weights = {});

  // The same fit with the smoothing chosen by generalised cross-validation (at least 4 points).
  static ThinPlateSpline fittedByCrossValidation(const std::vector<Eigen::Vector2d>& points, const std::vector<double>& values,
                                                 std::size_t maxCentres = 400, const std::vector<double>& weights = {});

  double operator()(const Eigen::Vector2d& q) const;
  // The gradient (dz/dx, dz/dy) at q.
  Eigen::Vector2d gradient(const Eigen::Vector2d& q) const;

  double smoothing() const { return smoothing_; }
  // The fitted heights' RMS distance from the given ones at the centres (mm), unweighted.
  double residualRms() const { return residualRms_; }
  // tr A(s): how many of the heights the fit follows (n at s = 0, 3 as s grows: a plane); known for
  // an interpolating fit and one chosen by cross-validation, NaN otherwise.
  double effectiveDegreesOfFreedom() const { return degreesOfFreedom_; }

 private:
  ThinPlateSpline() = default;
  void fit(const std::vector<double>& heights, double smoothing);

  std::vector<Eigen::Vector2d> centres_;
  std::vector<double> centreWeights_;  // ωᵢ, all 1 unless given
  Eigen::VectorXd coefficients_;  // one per centre, then the affine part a + b x + c y
  double smoothing_ = 0.0, residualRms_ = 0.0, degreesOfFreedom_ = 0.0;
};

// The generalised cross-validation score V(s) = n ‖W^½ (z − ẑ)‖² / tr(I − A)² of a thin-plate fit of
// `values` at `points` (all of them centres), and tr(I − A(s)) beside it: for reports, and to check
// the search against.
struct CrossValidationScore {
  double score = 0.0;
  double residualTrace = 0.0;
};
CrossValidationScore crossValidationScore(const std::vector<Eigen::Vector2d>& points, const std::vector<double>& values, double smoothing,
                                          const std::vector<double>& weights = {});

}  // namespace calvaria
