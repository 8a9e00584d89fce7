#pragma once
// Periodic least-squares approximating splines with an imposed accuracy (paper 002, section 2.2.1, figure
// 2c): a closed uniform cubic B-spline fitted to a contour's points by least squares, with as few control
// points as keep every point within the imposed maximum deviation of its corresponding spline point (the
// spline at the point's chord-length parameter). The accuracy is lowered automatically for short
// contours, as the papers do. Where the points leave a gap (a defect's rays that met no bone), a small
// penalty on the control points' third differences carries the contour's curvature across it.
//
//   points   a closed contour's points in order (2D, mm)
//   →        the spline, the imposed and the obtained maximum deviation, the mean deviation

#include <Eigen/Core>
#include <vector>

namespace calvaria {

inline constexpr double kSplineAccuracyMm = 1.0;  // the papers' default imposed accuracy in one point

struct PeriodicSplineOptions {
  double maximumDeviationMm = kSplineAccuracyMm;
  // A contour shorter than maximumDeviationMm / shortContourFraction gets fraction × its length instead:
  // 1 % keeps a 60 mm outline at 0.6 mm.
  double shortContourFraction = 0.01;
  // Weight of the control points' third differences against one point's squared deviation.
  double curvatureCarry = 1e-2;
};

class PeriodicSpline {
 public:
  PeriodicSpline() = default;
  explicit PeriodicSpline(std::vector<Eigen::Vector2d> controlPoints) : control_(std::move(controlPoints)) {}
  const std::vector<Eigen::Vector2d>& controlPoints() const { return control_; }
  // The point at parameter t (periodic with period 1).
  Eigen::Vector2d at(double t) const;
  // `count` points at equal arc lengths round the spline, the first at parameter `start`.
  std::vector<Eigen::Vector2d> sampleEvenly(int count, double start = 0.0) const;
  // The parameter of the spline point nearest `p` (to within 1/(64 × control points)).
  double nearestParameter(const Eigen::Vector2d& p) const;

 private:
  std::vector<Eigen::Vector2d> control_;
};

struct PeriodicSplineFit {
  PeriodicSpline spline;
  double imposedMm = 0.0;        // the maximum deviation asked of this contour
  double obtainedMm = 0.0;       // the largest deviation of a point from its spline point
  double meanDeviationMm = 0.0;
  bool met = false;              // obtainedMm ≤ imposedMm
};

// Throws calvaria::Error for fewer than 4 points, a non-finite point or an accuracy ≤ 0.
PeriodicSplineFit fitPeriodicSpline(const std::vector<Eigen::Vector2d>& points, const PeriodicSplineOptions& options = {});

}  // namespace calvaria
