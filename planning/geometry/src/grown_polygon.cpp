#include "calvaria/planning/geometry/grown_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

#include "calvaria/planning/common/error.hpp"

namespace calvaria {

double signedDistanceToPolygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& q) {
  double nearest = std::numeric_limits<double>::infinity();
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Eigen::Vector2d& a = polygon[j];
    const Eigen::Vector2d& b = polygon[i];
    const Eigen::Vector2d ab = b - a;
    const double t = std::clamp((q - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
    nearest = std::min(nearest, (a + t * ab - q).squaredNorm());
    if ((a.y() > q.y()) != (b.y() > q.y()) && q.x() < a.x() + (q.y() - a.y()) / (b.y() - a.y()) * ab.x()) inside = !inside;
  }
  return inside ? -std::sqrt(nearest) : std::sqrt(nearest);
}

GridRegion triangulateGrownPolygon(const std::vector<Eigen::Vector2d>& polygon, double distance, double gridMm) {
  if (!std::isfinite(distance) || distance < 0.0) throw Error("grown polygon: the distance must be 0 or more");
  return triangulateGrownPolygon(polygon, [distance](const Eigen::Vector2d&) { return distance; }, distance, gridMm);
}

GridRegion triangulateGrownPolygon(const std::vector<Eigen::Vector2d>& polygon, const std::function<double(const Eigen::Vector2d&)>& distanceAt,
                                   double largest, double gridMm) {
  if (polygon.size() < 3) throw Error("grown polygon: at least 3 points are needed");
  for (const Eigen::Vector2d& p : polygon)
    if (!p.allFinite()) throw Error("grown polygon: a point is not finite");
  if (!std::isfinite(largest) || largest < 0.0) throw Error("grown polygon: the largest distance must be 0 or more");
  // Beyond the grown border, ≤ 0 inside.
  const auto valueAt = [&](const Eigen::Vector2d& q) { return signedDistanceToPolygon(polygon, q) - distanceAt(q); };
  if (!std::isfinite(gridMm) || gridMm <= 0.0) throw Error("grown polygon: the grid step must be more than 0");
  Eigen::Vector2d low = polygon.front(), high = polygon.front();
  for (const Eigen::Vector2d& p : polygon) low = low.cwiseMin(p), high = high.cwiseMax(p);
  // A margin of two squares beyond the grown region: every border crosses inner squares.
  low -= Eigen::Vector2d::Constant(largest + 2.0 * gridMm);
  high += Eigen::Vector2d::Constant(largest + 2.0 * gridMm);
  const int nx = int(std::ceil((high.x() - low.x()) / gridMm)), ny = int(std::ceil((high.y() - low.y()) / gridMm));
  if (double(nx) * double(ny) > 16e6) throw Error("grown polygon: the grid would have more than 16 million squares");

  // The value at each node: distance beyond the grown border (≤ 0 inside). A node nearer the border
  // than a twentieth of a square is moved onto it (its value 0, inside), so that no triangle at the
  // border is a sliver and the border is not shifted.
  const auto node = [&](int i, int j) { return j * (nx + 1) + i; };
  std::vector<double> value(std::size_t(nx + 1) * std::size_t(ny + 1));
  std::vector<Eigen::Vector2d> position(value.size());
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const Eigen::Vector2d q = low + gridMm * Eigen::Vector2d(i, j);
      double v = valueAt(q);
      Eigen::Vector2d at = q;
      if (std::abs(v) < 0.05 * gridMm) {
        // Along the value's gradient to where it is 0.
        const double e = 0.01 * gridMm;
        const Eigen::Vector2d gradient(valueAt(q + Eigen::Vector2d(e, 0)) - valueAt(q - Eigen::Vector2d(e, 0)),
                                       valueAt(q + Eigen::Vector2d(0, e)) - valueAt(q - Eigen::Vector2d(0, e)));
        if (gradient.squaredNorm() > 1e-12) at = q - v * gradient * (2.0 * e) / gradient.squaredNorm();
        v = 0.0;
      }
      value[std::size_t(node(i, j))] = v;
      position[std::size_t(node(i, j))] = at;
    }

  GridRegion region;
  std::unordered_map<int, int> nodeVertex;
  std::map<std::pair<int, int>, int> edgeVertex;
  const auto vertexAtNode = [&](int n) {
    const auto [found, added] = nodeVertex.try_emplace(n, int(region.vertices.size()));
    if (added) region.vertices.push_back(position[std::size_t(n)]), region.gridNode.push_back(true);
    return found->second;
  };
  const auto vertexOnEdge = [&](int a, int b) {
    // A node on the border is the crossing itself.
    if (value[std::size_t(a)] == 0.0) return vertexAtNode(a);
    if (value[std::size_t(b)] == 0.0) return vertexAtNode(b);
    const std::pair<int, int> key(std::min(a, b), std::max(a, b));
    const auto [found, added] = edgeVertex.try_emplace(key, int(region.vertices.size()));
    if (added) {
      const double va = value[std::size_t(a)], vb = value[std::size_t(b)];
      region.vertices.push_back(position[std::size_t(a)] + (va / (va - vb)) * (position[std::size_t(b)] - position[std::size_t(a)]));
      region.gridNode.push_back(false);
    }
    return found->second;
  };
  const auto fan = [&](std::vector<int> loop) {
    loop.erase(std::unique(loop.begin(), loop.end()), loop.end());  // a border node met twice
    while (loop.size() > 1 && loop.front() == loop.back()) loop.pop_back();
    for (std::size_t k = 1; k + 1 < loop.size(); ++k) region.triangles.emplace_back(loop[0], loop[k], loop[k + 1]);
  };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int corner[4] = {node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)};  // counter-clockwise
      bool in[4];
      int count = 0;
      for (int k = 0; k < 4; ++k) count += in[k] = value[std::size_t(corner[k])] <= 0.0;
      if (count == 0) continue;
      // Two inside corners facing each other: joined through the square's middle when it is inside.
      if (count == 2 && in[0] == in[2]) {
        const double middle = 0.25 * (value[std::size_t(corner[0])] + value[std::size_t(corner[1])] + value[std::size_t(corner[2])] +
                                      value[std::size_t(corner[3])]);
        if (middle > 0.0) {
          for (int k = 0; k < 4; ++k)
            if (in[k])
              fan({vertexAtNode(corner[k]), vertexOnEdge(corner[k], corner[(k + 1) % 4]), vertexOnEdge(corner[(k + 3) % 4], corner[k])});
          continue;
        }
      }
      // Walk the square's border counter-clockwise: its inside corners and where it crosses the border.
      std::vector<int> loop;
      for (int k = 0; k < 4; ++k) {
        if (in[k]) loop.push_back(vertexAtNode(corner[k]));
        if (in[k] != in[(k + 1) % 4]) loop.push_back(vertexOnEdge(corner[k], corner[(k + 1) % 4]));
      }
      fan(loop);
    }

  // The border: edges used by one triangle, chained into loops; the longest is the outer one.
  std::map<std::pair<int, int>, int> directed;
  for (const Eigen::Vector3i& t : region.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  std::unordered_map<int, int> next;
  for (const auto& [edge, uses] : directed)
    if (!directed.contains({edge.second, edge.first})) next[edge.first] = edge.second;
  while (!next.empty()) {
    std::vector<int> loop{next.begin()->first};
    for (int at = next.begin()->second; at != loop.front(); loop.push_back(at), at = next[at])
      if (!next.contains(at) || loop.size() > region.vertices.size()) throw Error("grown polygon: its border does not close");
    for (const int v : loop) next.erase(v);
    region.borders.push_back(std::move(loop));
  }
  const auto length = [&](const std::vector<int>& loop) {
    double sum = 0.0;
    for (std::size_t k = 0; k < loop.size(); ++k)
      sum += (region.vertices[std::size_t(loop[(k + 1) % loop.size()])] - region.vertices[std::size_t(loop[k])]).norm();
    return sum;
  };
  std::sort(region.borders.begin(), region.borders.end(), [&](const auto& a, const auto& b) { return length(a) > length(b); });
  return region;
}

}  // namespace calvaria
