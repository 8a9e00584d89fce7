#include "calvaria/planning/mesh/self_intersection.hpp"

#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <iterator>
#include <vector>

#include "cgal_surface_mesh.hpp"

namespace calvaria {

std::size_t selfIntersectingFacePairs(const TriMesh& mesh) {
  const detail::SurfaceMesh surface = detail::toSurfaceMesh(mesh, "self-intersection check");
  using Face = detail::SurfaceMesh::Face_index;
  std::vector<std::pair<Face, Face>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(surface, std::back_inserter(pairs));
  return pairs.size();
}

}  // namespace calvaria
