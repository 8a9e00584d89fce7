// Grid thinning (paper 002's 0.4 mm grid): one point per occupied cell, the one nearest the cell's
// centre, so a scan ten times denser in one half weighs that half no more than the other.
#include <gtest/gtest.h>

#include <set>
#include <tuple>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/compare/grid_thinning.hpp"

namespace calvaria {
namespace {

TEST(GridThinning, KeepsOnePointPerCellNearestItsCentre) {
  // A 20 × 10 mm sheet sampled every 0.05 mm on the left half and every 0.5 mm on the right.
  std::vector<Eigen::RowVector3d> rows;
  for (double x = 0.0; x < 10.0; x += 0.05)
    for (double y = 0.0; y < 10.0; y += 0.05) rows.emplace_back(x, y, 0.1);
  for (double x = 10.0; x < 20.0; x += 0.5)
    for (double y = 0.0; y < 10.0; y += 0.5) rows.emplace_back(x, y, 0.1);
  Eigen::MatrixX3d points(static_cast<Eigen::Index>(rows.size()), 3);
  for (std::size_t i = 0; i < rows.size(); ++i) points.row(static_cast<Eigen::Index>(i)) = rows[i];

  const std::vector<Eigen::Index> kept = thinOnGrid(points, 0.4);
  std::set<std::tuple<long, long, long>> cells;
  std::size_t left = 0;
  for (Eigen::Index i : kept) {
    const Eigen::RowVector3d p = points.row(i);
    const auto cell = std::make_tuple(std::lround(std::floor(p.x() / 0.4)), std::lround(std::floor((p.y()) / 0.4)), 0L);
    EXPECT_TRUE(cells.insert(cell).second) << "two points kept in one cell";
    if (p.x() < 10.0) ++left;
  }
  // The dense half: 25 × 25 cells of 0.4 mm, one point each; the sparse half keeps all its 20 × 20.
  EXPECT_EQ(left, 25u * 25u);
  EXPECT_EQ(kept.size() - left, 20u * 20u);
  // In the dense half each kept point lies within a sample step of its cell's centre (in x and y).
  for (Eigen::Index i : kept) {
    const Eigen::RowVector3d p = points.row(i);
    if (p.x() >= 10.0) continue;
    const double cx = (std::floor(p.x() / 0.4) + 0.5) * 0.4, cy = (std::floor(p.y() / 0.4) + 0.5) * 0.4;
    EXPECT_LE(std::abs(p.x() - cx), 0.05 + 1e-9);
    EXPECT_LE(std::abs(p.y() - cy), 0.05 + 1e-9);
  }
  EXPECT_TRUE(std::is_sorted(kept.begin(), kept.end()));
}

TEST(GridThinning, ZeroKeepsEveryPointAndANegativeSizeIsRefused) {
  const Eigen::MatrixX3d points = Eigen::MatrixX3d::Random(50, 3);
  EXPECT_EQ(thinOnGrid(points, 0.0).size(), 50u);
  EXPECT_THROW(thinOnGrid(points, -0.4), Error);
  EXPECT_THROW(thinOnGrid(points, std::nan("")), Error);
}

}  // namespace
}  // namespace calvaria
