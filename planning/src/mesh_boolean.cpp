#include "calvaria/planning/mesh_boolean.hpp"

#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>

#include <string>
#include <vector>

#include "calvaria/planning/error.hpp"
#include "cgal_surface_mesh.hpp"

namespace calvaria {
namespace {

using detail::SurfaceMesh;
namespace PMP = CGAL::Polygon_mesh_processing;

template <typename Operation>
TriMesh corefine(const TriMesh& a, const TriMesh& b, const char* name, Operation operation) {
  SurfaceMesh first = detail::toSurfaceMesh(a, "boolean: the first");
  SurfaceMesh second = detail::toSurfaceMesh(b, "boolean: the second");
  SurfaceMesh result;
  if (!operation(first, second, result))
    throw Error(std::string("boolean ") + name + " failed: the result would not be a closed 2-manifold");
  return detail::toTriMesh(result);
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
