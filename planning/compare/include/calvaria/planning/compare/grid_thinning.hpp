#pragma once
// Grid thinning (paper 002, 2.2: "the measured point clouds were thinned using a grid of size 0.4 mm"):
// one point per occupied cell of a cubic grid, so that a dense scan and a coarse mesh weigh each
// square millimetre of surface alike in the statistics.

#include <Eigen/Core>
#include <vector>

namespace calvaria {

inline constexpr double kThinningGridMm = 0.4;

// Indices (ascending) of the points kept: in each cell the one nearest the cell's centre. A cell size
// of 0 keeps every point. Throws Error for a negative or non-finite size.
std::vector<Eigen::Index> thinOnGrid(const Eigen::MatrixX3d& points, double cellMm = kThinningGridMm);

// The rows of `points` at `indices`, in their order.
Eigen::MatrixX3d rowsAt(const Eigen::MatrixX3d& points, const std::vector<Eigen::Index>& indices);

}  // namespace calvaria
