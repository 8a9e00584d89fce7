#include "calvaria/planning/cutting/plane_section.hpp"

#include "calvaria/planning/geometry/polyline.hpp"

#include <algorithm>
#include <map>

namespace calvaria {
namespace {

using EdgeKey = std::pair<int, int>;  // the two vertices of an edge, smaller first

EdgeKey edgeKey(int a, int b) { return a < b ? EdgeKey{a, b} : EdgeKey{b, a}; }

}  // namespace

double SectionCurve::length() const {
  double total = polylineLength(points);
  if (closed && points.size() > 2) total += (points.front() - points.back()).norm();
  return total;
}

PlaneSection planeSection(const TriMesh& mesh, const Plane& plane) {
  const Eigen::Index vertexCount = mesh.V.rows();
  std::vector<double> distance(static_cast<std::size_t>(vertexCount));
  for (Eigen::Index v = 0; v < vertexCount; ++v) distance[static_cast<std::size_t>(v)] = plane.signedDistance(mesh.V.row(v).transpose());
  const auto above = [&](int v) { return distance[static_cast<std::size_t>(v)] >= 0.0; };

  // Each crossed edge becomes one point; each crossed face joins its two crossed edges.
  std::map<EdgeKey, int> pointOfEdge;
  std::vector<Eigen::Vector3d> points;
  std::vector<std::vector<int>> links;  // per point, the points it is joined to (two inside, one at a border)
  const auto pointOn = [&](int a, int b) {
    const auto [found, inserted] = pointOfEdge.try_emplace(edgeKey(a, b), static_cast<int>(points.size()));
    if (inserted) {
      const double da = distance[static_cast<std::size_t>(a)], db = distance[static_cast<std::size_t>(b)];
      const double t = da / (da - db);
      points.push_back(mesh.V.row(a).transpose() + t * (mesh.V.row(b) - mesh.V.row(a)).transpose());
      links.emplace_back();
    }
    return found->second;
  };
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    int crossing[2], count = 0;
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.F(f, k), b = mesh.F(f, (k + 1) % 3);
      if (above(a) != above(b)) crossing[count++] = pointOn(a, b);
    }
    if (count != 2) continue;  // not crossed (a triangle crosses on exactly 0 or 2 edges)
    links[static_cast<std::size_t>(crossing[0])].push_back(crossing[1]);
    links[static_cast<std::size_t>(crossing[1])].push_back(crossing[0]);
  }

  // Walk the links into curves: first from the ends (open curves), then the loops that remain.
  PlaneSection section;
  std::vector<bool> used(points.size(), false);
  const auto walk = [&](int start) {
    SectionCurve curve;
    int previous = -1, current = start;
    while (current >= 0 && !used[static_cast<std::size_t>(current)]) {
      used[static_cast<std::size_t>(current)] = true;
      curve.points.push_back(points[static_cast<std::size_t>(current)]);
      int next = -1;
      for (const int neighbour : links[static_cast<std::size_t>(current)])
        if (neighbour != previous && !used[static_cast<std::size_t>(neighbour)]) {
          next = neighbour;
          break;
        }
      if (next < 0) {
        // Closed when the walk came back to its start through a link.
        const auto& around = links[static_cast<std::size_t>(current)];
        curve.closed = curve.points.size() > 2 && std::find(around.begin(), around.end(), start) != around.end();
      }
      previous = current;
      current = next;
    }
    if (curve.points.size() >= 2) section.curves.push_back(std::move(curve));
  };
  for (std::size_t p = 0; p < points.size(); ++p)
    if (!used[p] && links[p].size() == 1) walk(static_cast<int>(p));
  for (std::size_t p = 0; p < points.size(); ++p)
    if (!used[p]) walk(static_cast<int>(p));
  std::sort(section.curves.begin(), section.curves.end(), [](const SectionCurve& a, const SectionCurve& b) { return a.length() > b.length(); });
  return section;
}

}  // namespace calvaria
