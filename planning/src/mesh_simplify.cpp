#include "calvaria/planning/mesh_simplify.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Bounded_normal_change_filter.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_policies.h>
#include <CGAL/Surface_mesh_simplification/Edge_collapse_visitor_base.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include "calvaria/planning/error.hpp"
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
  return detail::toTriMesh(surface);
}

}  // namespace calvaria
