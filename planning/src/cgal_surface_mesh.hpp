#pragma once
// Internal: conversion between TriMesh and CGAL's Surface_mesh, for the algorithms CGAL provides.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include "calvaria/planning/tri_mesh.hpp"

namespace calvaria::detail {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;

// Throws Error naming `role` when the mesh is not watertight or not a 2-manifold.
SurfaceMesh toSurfaceMesh(const TriMesh& mesh, const char* role);
TriMesh toTriMesh(const SurfaceMesh& mesh);

}  // namespace calvaria::detail
