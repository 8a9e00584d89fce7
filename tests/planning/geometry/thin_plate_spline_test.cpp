// The smoothing thin-plate spline of the cranioplasty plate: planes are kept whatever the smoothing,
// s = 0 interpolates, the cross-validation score is the textbook one (checked against the influence
// matrix built column by column), and on noisy samples of a skull-like cap the smoothing it picks
// removes most of the noise, near the best any smoothing could do. Tolerances in mm.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/geometry/thin_plate_spline.hpp"

namespace calvaria {
namespace {

std::vector<Eigen::Vector2d> randomPoints(std::size_t count, double half, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> along(-half, half);
  std::vector<Eigen::Vector2d> points;
  for (std::size_t i = 0; i < count; ++i) points.emplace_back(along(random), along(random));
  return points;
}

double plane(const Eigen::Vector2d& p) { return 2.0 + 0.3 * p.x() - 0.5 * p.y(); }

TEST(ThinPlateSpline, APlaneIsKeptAtAnySmoothingAndItsSlopeIsTheGradient) {
  const std::vector<Eigen::Vector2d> points = randomPoints(80, 30.0, 1);
  std::vector<double> heights;
  for (const Eigen::Vector2d& p : points) heights.push_back(plane(p));
  std::vector<ThinPlateSpline> fits;
  for (const double s : {0.0, 1.0, 1e4}) fits.emplace_back(points, heights, s);
  fits.push_back(ThinPlateSpline::fittedByCrossValidation(points, heights));
  for (const ThinPlateSpline& fit : fits)
    for (const Eigen::Vector2d& q : randomPoints(20, 40.0, 2)) {
      EXPECT_NEAR(fit(q), plane(q), 1e-6) << fit.smoothing();
      EXPECT_NEAR((fit.gradient(q) - Eigen::Vector2d(0.3, -0.5)).norm(), 0.0, 1e-6);
    }
}

TEST(ThinPlateSpline, NoSmoothingPassesThroughEveryHeight) {
  const std::vector<Eigen::Vector2d> points = randomPoints(120, 30.0, 3);
  std::vector<double> heights;
  for (const Eigen::Vector2d& p : points) heights.push_back(std::sin(p.x() / 7.0) * std::cos(p.y() / 9.0) * 4.0);
  const ThinPlateSpline fit(points, heights, 0.0);
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_NEAR(fit(points[i]), heights[i], 1e-7);
  EXPECT_NEAR(fit.residualRms(), 0.0, 1e-12);
  EXPECT_EQ(fit.effectiveDegreesOfFreedom(), 120.0);
}

TEST(ThinPlateSpline, GradientIsTheHeightsSlope) {
  const std::vector<Eigen::Vector2d> points = randomPoints(60, 30.0, 4);
  std::vector<double> heights;
  for (const Eigen::Vector2d& p : points) heights.push_back(0.01 * p.squaredNorm() + std::sin(p.y() / 5.0));
  const ThinPlateSpline fit(points, heights, 0.5);
  for (const Eigen::Vector2d& q : randomPoints(15, 25.0, 5)) {
    const double h = 1e-5;
    const Eigen::Vector2d numeric((fit(q + Eigen::Vector2d(h, 0)) - fit(q - Eigen::Vector2d(h, 0))) / (2 * h),
                                  (fit(q + Eigen::Vector2d(0, h)) - fit(q - Eigen::Vector2d(0, h))) / (2 * h));
    EXPECT_NEAR((fit.gradient(q) - numeric).norm(), 0.0, 1e-5);
  }
}

// V(s) = n ‖(I − A) z‖² / tr(I − A)², with A's column j the fit of the j-th unit vector at the points.
TEST(ThinPlateSpline, CrossValidationScoreIsTheDefinitionsFromTheInfluenceMatrix) {
  const std::vector<Eigen::Vector2d> points = randomPoints(30, 20.0, 6);
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0.0, 0.3);
  std::vector<double> heights;
  for (const Eigen::Vector2d& p : points) heights.push_back(0.02 * p.squaredNorm() + noise(random));
  const Eigen::Index n = Eigen::Index(points.size());
  for (const double s : {0.01, 1.0, 50.0}) {
    Eigen::MatrixXd influence(n, n);
    for (Eigen::Index j = 0; j < n; ++j) {
      std::vector<double> unit(points.size(), 0.0);
      unit[std::size_t(j)] = 1.0;
      const ThinPlateSpline fit(points, unit, s);
      for (Eigen::Index i = 0; i < n; ++i) influence(i, j) = fit(points[std::size_t(i)]);
    }
    const Eigen::MatrixXd residualMatrix = Eigen::MatrixXd::Identity(n, n) - influence;
    const Eigen::VectorXd residual = residualMatrix * Eigen::Map<const Eigen::VectorXd>(heights.data(), n);
    const double trace = residualMatrix.trace();
    const double expected = double(n) * residual.squaredNorm() / (trace * trace);
    const CrossValidationScore score = crossValidationScore(points, heights, s);
    EXPECT_NEAR(score.residualTrace, trace, 1e-6 * trace) << s;
    EXPECT_NEAR(score.score, expected, 1e-6 * expected) << s;
    // And the fit's own residual is the matrix's.
    EXPECT_NEAR(ThinPlateSpline(points, heights, s).residualRms(), std::sqrt(residual.squaredNorm() / double(n)), 1e-8);
  }
}

// Weighted: V(s) = n ‖W^½ (I − A) z‖² / tr(I − A)², A built the same way with the weights in every fit.
TEST(ThinPlateSpline, WeightedCrossValidationScoreIsTheDefinitionsFromTheInfluenceMatrix) {
  const std::vector<Eigen::Vector2d> points = randomPoints(30, 20.0, 8);
  std::mt19937 random(9);
  std::normal_distribution<double> noise(0.0, 0.3);
  std::uniform_real_distribution<double> weight(0.2, 20.0);
  std::vector<double> heights, weights;
  for (const Eigen::Vector2d& p : points) heights.push_back(0.02 * p.squaredNorm() + noise(random)), weights.push_back(weight(random));
  const Eigen::Index n = Eigen::Index(points.size());
  const Eigen::VectorXd root = Eigen::Map<const Eigen::VectorXd>(weights.data(), n).cwiseSqrt();
  for (const double s : {0.01, 1.0, 50.0}) {
    Eigen::MatrixXd influence(n, n);
    for (Eigen::Index j = 0; j < n; ++j) {
      std::vector<double> unit(points.size(), 0.0);
      unit[std::size_t(j)] = 1.0;
      const ThinPlateSpline fit(points, unit, s, 400, weights);
      for (Eigen::Index i = 0; i < n; ++i) influence(i, j) = fit(points[std::size_t(i)]);
    }
    const Eigen::MatrixXd residualMatrix = Eigen::MatrixXd::Identity(n, n) - influence;
    const Eigen::VectorXd residual = residualMatrix * Eigen::Map<const Eigen::VectorXd>(heights.data(), n);
    const double trace = residualMatrix.trace();
    const double expected = double(n) * root.cwiseProduct(residual).squaredNorm() / (trace * trace);
    const CrossValidationScore score = crossValidationScore(points, heights, s, weights);
    EXPECT_NEAR(score.residualTrace, trace, 1e-6 * trace) << s;
    EXPECT_NEAR(score.score, expected, 1e-6 * expected) << s;
    EXPECT_NEAR(ThinPlateSpline(points, heights, s, 400, weights).residualRms(), std::sqrt(residual.squaredNorm() / double(n)), 1e-8);
  }
}

// Heavy heights are followed, light ones smoothed: a cap with a step of 1 mm on its light half (a
// reconstruction that meets the bone a little low) keeps the heavy half within 0.05 mm, where the
// same fit without weights leaves it more than twice as far.
TEST(ThinPlateSpline, HeavyHeightsAreFollowedAndLightOnesSmoothed) {
  const auto cap = [](const Eigen::Vector2d& p) { return std::sqrt(90.0 * 90.0 - p.squaredNorm()) - 90.0; };
  const std::vector<Eigen::Vector2d> points = randomPoints(300, 30.0, 10);
  std::vector<double> heights, weights;
  for (const Eigen::Vector2d& p : points) {
    heights.push_back(cap(p) - (p.x() < 0.0 ? 1.0 : 0.0));
    weights.push_back(p.x() < 0.0 ? 1.0 : 100.0);
  }
  const double s = 20.0;
  const ThinPlateSpline weighted(points, heights, s, 400, weights), plain(points, heights, s, 400);
  double weightedWorst = 0.0, plainWorst = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (points[i].x() > 5.0) {
      weightedWorst = std::max(weightedWorst, std::abs(weighted(points[i]) - heights[i]));
      plainWorst = std::max(plainWorst, std::abs(plain(points[i]) - heights[i]));
    }
  EXPECT_LT(weightedWorst, 0.05);
  EXPECT_GT(plainWorst, 2.0 * weightedWorst);
  std::printf("heavy half 5 mm from a 1 mm step: %.3f mm off weighted, %.3f mm plain\n", weightedWorst, plainWorst);
  EXPECT_THROW(ThinPlateSpline(points, heights, s, 400, std::vector<double>(points.size(), 0.0)), Error);
  EXPECT_THROW(ThinPlateSpline(points, heights, s, 400, std::vector<double>(3, 1.0)), Error);
}

// A skull's outer table over a 70 mm region (a sphere of radius 90 mm), sampled at 500 points with
// 0.3 mm of noise (a mesher's staircase is about that), five seeds: the chosen smoothing's error
// against the true cap is under half the noise and within 1.5 times the best of 25 smoothings tried
// against the truth, and below an interpolating fit's.
TEST(ThinPlateSpline, CrossValidationRemovesMostOfTheNoiseOfASkullLikeCap) {
  const auto cap = [](const Eigen::Vector2d& p) { return std::sqrt(90.0 * 90.0 - p.squaredNorm()) - 90.0; };
  std::vector<double> errors, ratios;
  for (unsigned seed = 11; seed < 16; ++seed) {
    const std::vector<Eigen::Vector2d> points = randomPoints(500, 35.0, seed);
    std::mt19937 random(seed * 7);
    std::normal_distribution<double> noise(0.0, 0.3);
    std::vector<double> heights;
    for (const Eigen::Vector2d& p : points) heights.push_back(cap(p) + noise(random));
    const auto errorOf = [&](const ThinPlateSpline& fit) {
      double sum = 0.0;
      int count = 0;
      for (double x = -30.0; x <= 30.0; x += 2.0)
        for (double y = -30.0; y <= 30.0; y += 2.0, ++count) sum += std::pow(fit(Eigen::Vector2d(x, y)) - cap(Eigen::Vector2d(x, y)), 2);
      return std::sqrt(sum / count);
    };
    const ThinPlateSpline chosen = ThinPlateSpline::fittedByCrossValidation(points, heights, 500);
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 25; ++k) best = std::min(best, errorOf(ThinPlateSpline(points, heights, std::pow(10.0, -3.0 + 0.25 * k), 500)));
    const double error = errorOf(chosen);
    EXPECT_LT(error, 0.5 * 0.3) << seed;
    EXPECT_LT(error, 1.5 * best) << seed;
    EXPECT_LT(error, errorOf(ThinPlateSpline(points, heights, 0.0, 500))) << seed;
    EXPECT_GT(chosen.effectiveDegreesOfFreedom(), 3.0);
    EXPECT_LT(chosen.effectiveDegreesOfFreedom(), 250.0);
    errors.push_back(error);
    ratios.push_back(error / best);
  }
  std::printf("cap error with the chosen smoothing: %.3f..%.3f mm (noise 0.3 mm); to the best smoothing's: %.2f..%.2fx\n",
              *std::min_element(errors.begin(), errors.end()), *std::max_element(errors.begin(), errors.end()),
              *std::min_element(ratios.begin(), ratios.end()), *std::max_element(ratios.begin(), ratios.end()));
}

TEST(ThinPlateSpline, BadInputIsRefusedByName) {
  const std::vector<Eigen::Vector2d> line{{0, 0}, {1, 1}, {2, 2}, {3, 3}};
  EXPECT_THROW(ThinPlateSpline::fittedByCrossValidation(line, {0, 1, 2, 3}), Error);
  EXPECT_THROW(ThinPlateSpline(randomPoints(10, 5.0, 1), std::vector<double>(10, 0.0), -1.0), Error);
  std::vector<double> withNan(10, 0.0);
  withNan[3] = std::nan("");
  EXPECT_THROW(ThinPlateSpline(randomPoints(10, 5.0, 1), withNan, 0.0), Error);
  EXPECT_THROW(ThinPlateSpline::fittedByCrossValidation(randomPoints(3, 5.0, 1), {0, 1, 2}), Error);
}

}  // namespace
}  // namespace calvaria
