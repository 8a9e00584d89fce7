#pragma once
// A smoothing thin-plate spline z = f(x, y): the surface of least bending energy that passes near
// scattered heights. It carries the bone around a defect smoothly across the hole, with the slopes
// the bone has at the border.

#include <Eigen/Core>
#include <vector>

namespace calvaria {

class ThinPlateSpline {
 public:
  // Fits heights `values` at `points`. `smoothing` (mm²) trades closeness for smoothness: 0
  // interpolates. At most `maxCentres` of the points, evenly picked, carry the spline. Throws Error for
  // fewer than 3 points or points on a line.
  ThinPlateSpline(const std::vector<Eigen::Vector2d>& points, const std::vector<double>& values, double smoothing,
                  std::size_t maxCentres = 400);

  double operator()(const Eigen::Vector2d& q) const;

 private:
  std::vector<Eigen::Vector2d> centres_;
  Eigen::VectorXd weights_;  // one per centre, then the affine part a + b x + c y
};

}  // namespace calvaria
