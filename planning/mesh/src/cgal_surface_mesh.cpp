#include "cgal_surface_mesh.hpp"

namespace calvaria::detail {

SurfaceMesh toSurfaceMesh(const TriMesh& mesh, const char* role) { return toSurfaceMeshOf<SurfaceMesh>(mesh, role); }

TriMesh toTriMesh(const SurfaceMesh& mesh) { return toTriMeshOf(mesh); }

}  // namespace calvaria::detail
