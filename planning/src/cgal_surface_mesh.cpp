#include "cgal_surface_mesh.hpp"

#include <string>
#include <vector>

#include "calvaria/planning/error.hpp"
#include "calvaria/planning/mesh_topology.hpp"

namespace calvaria::detail {

SurfaceMesh toSurfaceMesh(const TriMesh& mesh, const char* role) {
  if (!isWatertight(mesh))
    throw Error(std::string(role) + " mesh is not watertight (close it or run clean_mesh first)");
  SurfaceMesh out;
  out.reserve(static_cast<SurfaceMesh::size_type>(mesh.V.rows()), static_cast<SurfaceMesh::size_type>(3 * mesh.F.rows()),
              static_cast<SurfaceMesh::size_type>(mesh.F.rows()));
  std::vector<SurfaceMesh::Vertex_index> vertices(static_cast<std::size_t>(mesh.V.rows()));
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    vertices[static_cast<std::size_t>(v)] = out.add_vertex(Kernel::Point_3(mesh.V(v, 0), mesh.V(v, 1), mesh.V(v, 2)));
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    if (out.add_face(vertices[static_cast<std::size_t>(mesh.F(f, 0))], vertices[static_cast<std::size_t>(mesh.F(f, 1))],
                     vertices[static_cast<std::size_t>(mesh.F(f, 2))]) == SurfaceMesh::null_face())
      throw Error(std::string(role) + " mesh is not a 2-manifold (a vertex joins separate fans)");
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

}  // namespace calvaria::detail
