#include "calvaria/planning/mesh_boolean.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Surface_mesh.h>

#include <string>
#include <vector>

#include "calvaria/planning/error.hpp"
#include "calvaria/planning/mesh_topology.hpp"

namespace calvaria {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

SurfaceMesh toSurfaceMesh(const TriMesh& mesh, const char* role) {
  if (!meshStatistics(mesh).watertight)
    throw Error(std::string("boolean: the ") + role + " mesh is not watertight (close it or run clean_mesh first)");
  SurfaceMesh out;
  out.reserve(static_cast<SurfaceMesh::size_type>(mesh.V.rows()), static_cast<SurfaceMesh::size_type>(3 * mesh.F.rows()),
              static_cast<SurfaceMesh::size_type>(mesh.F.rows()));
  std::vector<SurfaceMesh::Vertex_index> vertices(static_cast<std::size_t>(mesh.V.rows()));
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    vertices[static_cast<std::size_t>(v)] = out.add_vertex(Kernel::Point_3(mesh.V(v, 0), mesh.V(v, 1), mesh.V(v, 2)));
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    if (out.add_face(vertices[static_cast<std::size_t>(mesh.F(f, 0))], vertices[static_cast<std::size_t>(mesh.F(f, 1))],
                     vertices[static_cast<std::size_t>(mesh.F(f, 2))]) == SurfaceMesh::null_face())
      throw Error(std::string("boolean: the ") + role + " mesh is not a 2-manifold (a vertex joins separate fans)");
  return out;
}

TriMesh toTriMesh(const SurfaceMesh& mesh) {
  TriMesh out;
  out.V.resize(static_cast<Eigen::Index>(mesh.number_of_vertices()), 3);
  std::vector<int> index(mesh.num_vertices(), -1);  // Surface_mesh may keep removed vertices' slots
  Eigen::Index next = 0;
  for (const auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    out.V.row(next) << p.x(), p.y(), p.z();
    index[v.idx()] = static_cast<int>(next++);
  }
  out.F.resize(static_cast<Eigen::Index>(mesh.number_of_faces()), 3);
  Eigen::Index f = 0;
  for (const auto face : mesh.faces()) {
    int c = 0;
    for (const auto v : CGAL::vertices_around_face(mesh.halfedge(face), mesh)) out.F(f, c++) = index[v.idx()];
    ++f;
  }
  return out;
}

template <typename Operation>
TriMesh corefine(const TriMesh& a, const TriMesh& b, const char* name, Operation operation) {
  SurfaceMesh first = toSurfaceMesh(a, "first");
  SurfaceMesh second = toSurfaceMesh(b, "second");
  SurfaceMesh result;
  if (!operation(first, second, result))
    throw Error(std::string("boolean ") + name + " failed: the result would not be a closed 2-manifold");
  return toTriMesh(result);
}

}  // namespace

TriMesh meshDifference(const TriMesh& a, const TriMesh& b) {
  return corefine(a, b, "difference", [](SurfaceMesh& x, SurfaceMesh& y, SurfaceMesh& out) {
    return PMP::corefine_and_compute_difference(x, y, out);
  });
}

TriMesh meshIntersection(const TriMesh& a, const TriMesh& b) {
  return corefine(a, b, "intersection", [](SurfaceMesh& x, SurfaceMesh& y, SurfaceMesh& out) {
    return PMP::corefine_and_compute_intersection(x, y, out);
  });
}

}  // namespace calvaria
