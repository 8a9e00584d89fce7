#pragma once
// Internal: conversion between TriMesh and CGAL's Surface_mesh, for the algorithms CGAL provides.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <string>
#include <vector>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria::detail {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;

// Throws Error naming `role` when the mesh is not watertight or not a 2-manifold.
SurfaceMesh toSurfaceMesh(const TriMesh& mesh, const char* role);
TriMesh toTriMesh(const SurfaceMesh& mesh);

// The same for a Surface_mesh of any kernel's points (exact constructions, for booleans that the
// rounded kind cannot finish).
template <typename Mesh>
Mesh toSurfaceMeshOf(const TriMesh& mesh, const char* role) {
  if (!isWatertight(mesh)) throw Error(std::string(role) + " mesh is not watertight (close it or run clean_mesh first)");
  using Point = typename Mesh::Point;
  Mesh out;
  std::vector<typename Mesh::Vertex_index> vertices(static_cast<std::size_t>(mesh.V.rows()));
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) vertices[static_cast<std::size_t>(v)] = out.add_vertex(Point(mesh.V(v, 0), mesh.V(v, 1), mesh.V(v, 2)));
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    if (out.add_face(vertices[static_cast<std::size_t>(mesh.F(f, 0))], vertices[static_cast<std::size_t>(mesh.F(f, 1))],
                     vertices[static_cast<std::size_t>(mesh.F(f, 2))]) == Mesh::null_face())
      throw Error(std::string(role) + " mesh is not a 2-manifold (a vertex joins separate fans)");
  return out;
}

template <typename Mesh>
TriMesh toTriMeshOf(const Mesh& mesh) {
  TriMesh out;
  out.V.resize(static_cast<Eigen::Index>(mesh.number_of_vertices()), 3);
  std::vector<int> index(mesh.num_vertices(), -1);  // Surface_mesh may keep removed vertices' slots
  Eigen::Index next = 0;
  for (const auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    out.V.row(next) << CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z());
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
