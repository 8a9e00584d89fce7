#include "calvaria/planning/mesh/mesh_simplify.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/repair_self_intersections.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Bounded_normal_change_filter.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_policies.h>
#include <CGAL/Surface_mesh_simplification/Edge_collapse_visitor_base.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <algorithm>
#include <vector>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "cgal_surface_mesh.hpp"

namespace calvaria {
namespace {

namespace SMS = CGAL::Surface_mesh_simplification;
using detail::Kernel;
using detail::SurfaceMesh;

// Reports progress every few thousand collapses.
struct ProgressVisitor : SMS::Edge_collapse_visitor_base<SurfaceMesh> {
  const std::function<void(double)>* progress = nullptr;
  std::size_t toRemove = 1;
  std::size_t removed = 0;
  void OnCollapsed(const SMS::Edge_profile<SurfaceMesh>&, SurfaceMesh::Vertex_index) {
    if (++removed % 8192 == 0 && progress && *progress) (*progress)(std::min(1.0, double(removed) / double(toRemove)));
  }
};

}  // namespace

TriMesh simplifyMesh(const TriMesh& mesh, std::size_t targetFaces, const std::function<void(double)>& progress) {
  if (targetFaces < 4) throw Error("simplify: the target must be at least 4 triangles");
  if (static_cast<std::size_t>(mesh.F.rows()) <= targetFaces) return mesh;
  SurfaceMesh surface = detail::toSurfaceMesh(mesh, "simplify: the input");
  using Policies = SMS::GarlandHeckbert_plane_policies<SurfaceMesh, Kernel>;
  Policies policies(surface);
  // CGAL 5.5 counts edges; a closed triangle mesh has 3/2 edges per face.
  SMS::Count_stop_predicate<SurfaceMesh> stop(3 * targetFaces / 2);
  ProgressVisitor visitor;
  visitor.progress = &progress;
  visitor.toRemove = (static_cast<std::size_t>(mesh.F.rows()) - targetFaces) / 2;  // one collapse removes two faces
  SMS::edge_collapse(surface, stop,
                     CGAL::parameters::get_cost(policies.get_cost())
                         .get_placement(policies.get_placement())
                         .filter(SMS::Bounded_normal_change_filter<>())
                         .visitor(visitor));
  // A collapse checks its own fan, not the far side of a thin wall: where two collapsed sheets of
  // bone pass through each other, the faces involved are removed and the holes filled again, so
  // that booleans (cuts, defects) can rely on a surface that does not intersect itself.
  namespace PMP = CGAL::Polygon_mesh_processing;
  if (!PMP::does_self_intersect(surface)) return detail::toTriMesh(surface);
  PMP::experimental::remove_self_intersections(surface, CGAL::parameters::preserve_genus(false));
  // Filling can close off a few faces as a crumb of their own: the mesh keeps as many parts as it had.
  const std::vector<TriMesh> parts = connectedParts(detail::toTriMesh(surface));
  const auto had = static_cast<std::size_t>(connectedComponents(mesh).count);
  TriMesh repaired;
  for (std::size_t k = 0; k < std::min(had, parts.size()); ++k) appendMesh(repaired, parts[k]);
  return repaired;
}

}  // namespace calvaria
