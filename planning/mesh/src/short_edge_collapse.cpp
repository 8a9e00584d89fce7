#include "calvaria/planning/mesh/short_edge_collapse.hpp"

#include <CGAL/boost/graph/Euler_operations.h>

#include <vector>

#include "cgal_surface_mesh.hpp"

namespace calvaria {

TriMesh withoutShortEdges(const TriMesh& mesh, double shortestMm) {
  detail::SurfaceMesh surface = detail::toSurfaceMesh(mesh, "short edges: the");
  const double squared = shortestMm * shortestMm;
  const auto shortEdge = [&](detail::SurfaceMesh::Edge_index e) {
    return CGAL::squared_distance(surface.point(surface.vertex(e, 0)), surface.point(surface.vertex(e, 1))) < squared;
  };
  // A collapse can make a neighbour short: again until none is left that may go.
  for (bool collapsed = true; collapsed;) {
    collapsed = false;
    std::vector<detail::SurfaceMesh::Edge_index> candidates;
    for (const auto e : surface.edges())
      if (shortEdge(e)) candidates.push_back(e);
    for (const auto e : candidates) {
      if (surface.is_removed(e) || !shortEdge(e) || !CGAL::Euler::does_satisfy_link_condition(e, surface)) continue;
      const auto middle = CGAL::midpoint(surface.point(surface.vertex(e, 0)), surface.point(surface.vertex(e, 1)));
      const auto kept = CGAL::Euler::collapse_edge(e, surface);
      surface.point(kept) = middle;
      collapsed = true;
    }
  }
  surface.collect_garbage();
  return detail::toTriMesh(surface);
}

}  // namespace calvaria
