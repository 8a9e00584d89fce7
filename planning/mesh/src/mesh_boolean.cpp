#include "calvaria/planning/mesh/mesh_boolean.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>

#include <exception>
#include <string>
#include <vector>

#include "calvaria/planning/common/error.hpp"
#include "cgal_surface_mesh.hpp"

namespace calvaria {
namespace {

using detail::SurfaceMesh;
namespace PMP = CGAL::Polygon_mesh_processing;

using ExactMesh = CGAL::Surface_mesh<CGAL::Exact_predicates_exact_constructions_kernel::Point_3>;

template <typename Mesh, typename Operation>
TriMesh corefineIn(const TriMesh& a, const TriMesh& b, const char* name, Operation operation) {
  Mesh first = detail::toSurfaceMeshOf<Mesh>(a, "boolean: the first");
  Mesh second = detail::toSurfaceMeshOf<Mesh>(b, "boolean: the second");
  Mesh result;
  bool made = false;
  try {
    made = operation(first, second, result);
  } catch (const std::exception& error) {
    // CGAL's own checks (constraints that cross where rounded intersection points meet) end up here.
    throw Error(std::string("boolean ") + name + " failed: " + error.what());
  }
  if (!made) throw Error(std::string("boolean ") + name + " failed: the result would not be a closed 2-manifold");
  return detail::toTriMeshOf(result);
}

// Intersection points rounded to doubles are fast and almost always enough; where two of them
// meet in a way the rounding gets wrong, the boolean is done again with exact constructions.
template <typename Operation>
TriMesh corefine(const TriMesh& a, const TriMesh& b, const char* name, Operation operation) {
  try {
    return corefineIn<SurfaceMesh>(a, b, name, operation);
  } catch (const Error&) {
    return corefineIn<ExactMesh>(a, b, name, operation);
  }
}

}  // namespace

TriMesh meshDifference(const TriMesh& a, const TriMesh& b) {
  return corefine(a, b, "difference", [](auto& x, auto& y, auto& out) {
    return PMP::corefine_and_compute_difference(x, y, out);
  });
}

TriMesh meshIntersection(const TriMesh& a, const TriMesh& b) {
  return corefine(a, b, "intersection", [](auto& x, auto& y, auto& out) {
    return PMP::corefine_and_compute_intersection(x, y, out);
  });
}

}  // namespace calvaria
