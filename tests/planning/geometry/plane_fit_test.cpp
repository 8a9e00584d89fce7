// Cutting planes from indicated points: through three points, and the least-squares plane standing
// perpendicular to the bone (the mean surface normal lies in it). Exact inputs give exact planes.
#include <gtest/gtest.h>

#include "calvaria/planning/geometry/plane_fit.hpp"

namespace calvaria {
namespace {

TEST(PlaneFit, ThreePointsGiveThePlaneThroughThemAndPointsOnALineNone) {
  const auto plane = planeThroughPoints(Eigen::Vector3d(0, 0, 5), Eigen::Vector3d(10, 0, 5), Eigen::Vector3d(0, 10, 5));
  ASSERT_TRUE(plane);
  EXPECT_NEAR((plane->normal - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(plane->signedDistance(Eigen::Vector3d(3, 7, 5)), 0.0, 1e-12);
  // 0.05 mm off the line through the other two: under the 0.1 mm the triangle must be high.
  EXPECT_FALSE(planeThroughPoints(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(10, 0, 0), Eigen::Vector3d(5, 0.05, 0)));
}

TEST(PlaneFit, APerpendicularPlaneContainsTheMeanNormalAndFitsThePointsBest) {
  // Points along y on a flat bone whose outward normal is +z, wobbling ±0.2 mm in x: the plane is
  // x = 0 (normal ±x), with the points 0.2 mm RMS off it (the wobble is symmetric about y = 15).
  const std::vector<Eigen::Vector3d> points{{0.2, 0, 0}, {-0.2, 10, 0}, {-0.2, 20, 0}, {0.2, 30, 0}};
  const std::vector<Eigen::Vector3d> normals(points.size(), Eigen::Vector3d::UnitZ());
  const auto fit = fitPerpendicularPlane(points, normals);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(std::abs(fit->plane.normal.x()), 1.0, 1e-12);
  EXPECT_NEAR(fit->plane.normal.dot(Eigen::Vector3d::UnitZ()), 0.0, 1e-12);
  EXPECT_NEAR(fit->plane.signedDistance(Eigen::Vector3d(0, 15, 0)), 0.0, 1e-12);
  EXPECT_NEAR(fit->rmsDistanceMm, 0.2, 1e-12);
  // Two points are enough; one spot, or normals that cancel, are not.
  EXPECT_TRUE(fitPerpendicularPlane(std::span(points).first(2), std::span(normals).first(2)));
  const std::vector<Eigen::Vector3d> same{{1, 2, 3}, {1, 2, 3}};
  EXPECT_FALSE(fitPerpendicularPlane(same, std::span(normals).first(2)));
  const std::vector<Eigen::Vector3d> opposite{Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()};
  EXPECT_FALSE(fitPerpendicularPlane(std::span(points).first(2), opposite));
}

}  // namespace
}  // namespace calvaria
