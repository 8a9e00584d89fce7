#include "calvaria/planning/mesh/surface_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace calvaria {

Eigen::MatrixX3d sampleSurface(const TriMesh& mesh, std::size_t count, const std::vector<bool>* excluded,
                               std::vector<int>* faceOfPoint) {
  const Eigen::VectorXd areas = faceAreas(mesh);
  std::vector<double> cumulative(static_cast<std::size_t>(mesh.F.rows()));
  double total = 0.0;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    if (!excluded || !(*excluded)[static_cast<std::size_t>(f)]) total += areas(f);
    cumulative[static_cast<std::size_t>(f)] = total;
  }
  Eigen::MatrixX3d points(static_cast<Eigen::Index>(total > 0.0 ? count : 0), 3);
  if (faceOfPoint) faceOfPoint->assign(static_cast<std::size_t>(points.rows()), 0);
  // The R2 sequence (generalised golden ratio) spreads the in-face positions without clumping.
  constexpr double g = 1.32471795724474602596;
  const double a1 = 1.0 / g, a2 = 1.0 / (g * g);
  for (Eigen::Index k = 0; k < points.rows(); ++k) {
    const double target = (static_cast<double>(k) + 0.5) / static_cast<double>(count) * total;
    const auto face = static_cast<Eigen::Index>(std::lower_bound(cumulative.begin(), cumulative.end(), target) - cumulative.begin());
    double u = std::fmod(0.5 + a1 * static_cast<double>(k), 1.0), v = std::fmod(0.5 + a2 * static_cast<double>(k), 1.0);
    if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;  // fold the unit square onto the triangle
    const Eigen::RowVector3d a = mesh.V.row(mesh.F(face, 0)), b = mesh.V.row(mesh.F(face, 1)), c = mesh.V.row(mesh.F(face, 2));
    points.row(k) = a + u * (b - a) + v * (c - a);
    if (faceOfPoint) (*faceOfPoint)[static_cast<std::size_t>(k)] = static_cast<int>(face);
  }
  return points;
}

}  // namespace calvaria
