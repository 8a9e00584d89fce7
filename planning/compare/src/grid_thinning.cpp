#include "calvaria/planning/compare/grid_thinning.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "calvaria/planning/common/error.hpp"

namespace calvaria {

std::vector<Eigen::Index> thinOnGrid(const Eigen::MatrixX3d& points, double cellMm) {
  if (!std::isfinite(cellMm) || cellMm < 0.0) throw Error("the thinning grid must be 0 (none) or a positive size in mm");
  std::vector<Eigen::Index> kept;
  if (cellMm == 0.0 || points.rows() == 0) {
    kept.resize(static_cast<std::size_t>(points.rows()));
    for (Eigen::Index i = 0; i < points.rows(); ++i) kept[static_cast<std::size_t>(i)] = i;
    return kept;
  }
  const Eigen::RowVector3d origin = points.colwise().minCoeff();
  const Eigen::RowVector3d extent = points.colwise().maxCoeff() - origin;
  if ((extent.array() / cellMm).maxCoeff() >= double(1 << 21))
    throw Error("the points span too many thinning cells (" + std::to_string(extent.maxCoeff()) + " mm across)");
  struct Best {
    Eigen::Index index;
    double squared;
  };
  std::unordered_map<std::uint64_t, Best> cells;
  cells.reserve(static_cast<std::size_t>(points.rows()));
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const Eigen::RowVector3d local = (points.row(i) - origin) / cellMm;
    const Eigen::RowVector3d cell = local.array().floor();
    const double squared = (local - cell - Eigen::RowVector3d::Constant(0.5)).squaredNorm();
    const std::uint64_t key = (std::uint64_t(cell.x()) << 42) | (std::uint64_t(cell.y()) << 21) | std::uint64_t(cell.z());
    auto [it, inserted] = cells.try_emplace(key, Best{i, squared});
    if (!inserted && squared < it->second.squared) it->second = {i, squared};
  }
  kept.reserve(cells.size());
  for (const auto& [key, best] : cells) kept.push_back(best.index);
  std::sort(kept.begin(), kept.end());
  return kept;
}

Eigen::MatrixX3d rowsAt(const Eigen::MatrixX3d& points, const std::vector<Eigen::Index>& indices) {
  Eigen::MatrixX3d rows(static_cast<Eigen::Index>(indices.size()), 3);
  for (std::size_t i = 0; i < indices.size(); ++i) rows.row(static_cast<Eigen::Index>(i)) = points.row(indices[i]);
  return rows;
}

}  // namespace calvaria
