// A polygon grown by a distance and triangulated on a grid (a cranioplasty plate's outline and its
// height-field grid): the area is the grown polygon's (exact for a square: its sides, quarter circles
// at its corners), the border lies at the distance, and the triangles form one oriented sheet.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/geometry/grown_polygon.hpp"

namespace calvaria {
namespace {

double areaOf(const GridRegion& region) {
  double area = 0.0;
  for (const Eigen::Vector3i& t : region.triangles) {
    const Eigen::Vector2d a = region.vertices[std::size_t(t[0])], b = region.vertices[std::size_t(t[1])], c = region.vertices[std::size_t(t[2])];
    const double twice = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    EXPECT_GT(twice, 0.0) << "a triangle is clockwise or flat";
    area += 0.5 * twice;
  }
  return area;
}

// Each edge once in each direction inside, once alone on the border.
void expectOneSheet(const GridRegion& region) {
  std::map<std::pair<int, int>, int> uses;
  for (const Eigen::Vector3i& t : region.triangles)
    for (int k = 0; k < 3; ++k) ++uses[{t[k], t[(k + 1) % 3]}];
  std::size_t border = 0;
  for (const auto& [edge, count] : uses) {
    EXPECT_EQ(count, 1);
    border += !uses.contains({edge.second, edge.first});
  }
  std::size_t loops = 0;
  for (const std::vector<int>& loop : region.borders) loops += loop.size();
  EXPECT_EQ(border, loops);
}

TEST(GrownPolygon, ASquareGrownBy5mmHasItsSidesAndRoundedCorners) {
  const std::vector<Eigen::Vector2d> square{{0, 0}, {20, 0}, {20, 20}, {0, 20}};
  const GridRegion region = triangulateGrownPolygon(square, 5.0, 0.5);
  const double expected = 400.0 + 4.0 * 20.0 * 5.0 + M_PI * 25.0;
  EXPECT_NEAR(areaOf(region), expected, 0.002 * expected);
  ASSERT_EQ(region.borders.size(), 1u);
  for (const int v : region.borders[0]) EXPECT_NEAR(signedDistanceToPolygon(square, region.vertices[std::size_t(v)]), 5.0, 0.02);
  expectOneSheet(region);
  // Not grown: the square itself, clockwise given (its sides and corners on grid nodes).
  const std::vector<Eigen::Vector2d> clockwise{{0, 0}, {0, 20}, {20, 20}, {20, 0}};
  EXPECT_NEAR(areaOf(triangulateGrownPolygon(clockwise, 0.0, 0.5)), 400.0, 0.01);
}

// An L whose notch the growth fills in part: the area against a fine count of the points within the
// distance (an independent estimate).
TEST(GrownPolygon, AConcavePolygonsAreaIsTheCountOfPointsWithinTheDistance) {
  const std::vector<Eigen::Vector2d> l{{0, 0}, {30, 0}, {30, 10}, {10, 10}, {10, 30}, {0, 30}};
  const GridRegion region = triangulateGrownPolygon(l, 4.0, 0.5);
  double counted = 0.0;
  const double step = 0.1;
  for (double x = -6.0; x <= 36.0; x += step)
    for (double y = -6.0; y <= 36.0; y += step) counted += signedDistanceToPolygon(l, Eigen::Vector2d(x, y)) <= 4.0 ? step * step : 0.0;
  EXPECT_NEAR(areaOf(region), counted, 0.005 * counted);
  ASSERT_EQ(region.borders.size(), 1u);
  expectOneSheet(region);
}

// A distance that varies round the polygon (a plate's overlap smaller toward one side): a point at
// the origin grown by 5 mm + 3 mm cos θ is the curve r = 5 + 3 cos θ; every border vertex on it, the
// area its ∫ r²/2 dθ = π (25 + 9/2).
TEST(GrownPolygon, AVaryingDistanceGivesTheCurveItDescribes) {
  const std::vector<Eigen::Vector2d> dot{{-0.001, -0.001}, {0.001, -0.001}, {0.0, 0.001}};
  const auto distance = [](const Eigen::Vector2d& q) { return q.norm() < 1e-9 ? 5.0 : 5.0 + 3.0 * q.x() / q.norm(); };
  const GridRegion region = triangulateGrownPolygon(dot, distance, 8.0, 0.25);
  expectOneSheet(region);
  ASSERT_EQ(region.borders.size(), 1u);
  for (const int v : region.borders.front()) EXPECT_NEAR(region.vertices[std::size_t(v)].norm(), distance(region.vertices[std::size_t(v)]), 0.01);
  EXPECT_NEAR(areaOf(region), M_PI * (25.0 + 4.5), 0.01 * M_PI * 29.5);
}

TEST(GrownPolygon, BadInputIsRefused) {
  EXPECT_THROW(triangulateGrownPolygon({{0, 0}, {1, 0}}, 1.0, 0.5), Error);
  EXPECT_THROW(triangulateGrownPolygon({{0, 0}, {1, 0}, {0, 1}}, -1.0, 0.5), Error);
  EXPECT_THROW(triangulateGrownPolygon({{0, 0}, {1, 0}, {0, 1}}, 1.0, 0.0), Error);
  EXPECT_THROW(triangulateGrownPolygon({{0, 0}, {1e6, 0}, {0, 1e6}}, 1.0, 0.1), Error);
}

}  // namespace
}  // namespace calvaria
