#include "calvaria/planning/mesh/shell_thickening.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>

#include "calvaria/planning/common/error.hpp"

namespace calvaria {

TriMesh thickenInward(const TriMesh& surface, double thicknessMm) {
  if (!(thicknessMm > 0.0) || !std::isfinite(thicknessMm)) throw Error(fmt::format("the shell's thickness must be a positive number of mm, not {}", thicknessMm));
  const Eigen::Index n = surface.V.rows(), faces = surface.F.rows();
  // Border edges are the directed edges whose reverse no face has.
  std::map<std::pair<int, int>, int> uses;
  for (Eigen::Index f = 0; f < faces; ++f)
    for (int k = 0; k < 3; ++k) ++uses[{surface.F(f, k), surface.F(f, (k + 1) % 3)}];
  std::vector<std::pair<int, int>> border;
  for (const auto& [edge, count] : uses)
    if (!uses.contains({edge.second, edge.first})) border.push_back(edge);
  if (border.empty()) throw Error("the surface has no border: it is closed already, there is nothing to join its inside to");

  TriMesh solid;
  solid.V.resize(2 * n, 3);
  solid.V.topRows(n) = surface.V;
  solid.V.bottomRows(n) = surface.V - thicknessMm * vertexNormals(surface);
  solid.F.resize(2 * faces + 2 * static_cast<Eigen::Index>(border.size()), 3);
  solid.F.topRows(faces) = surface.F;
  for (Eigen::Index f = 0; f < faces; ++f)  // the inside, turned to face into the shell's hollow
    solid.F.row(faces + f) << surface.F(f, 0) + int(n), surface.F(f, 2) + int(n), surface.F(f, 1) + int(n);
  // Each border edge a→b of the outside gets a quad down to a'→b' of the inside, wound so that every
  // edge is met once each way.
  Eigen::Index next = 2 * faces;
  for (const auto& [a, b] : border) {
    solid.F.row(next++) << b, a, a + int(n);
    solid.F.row(next++) << b, a + int(n), b + int(n);
  }
  return solid;
}

}  // namespace calvaria
