#pragma once
// Fewer triangles for the same surface: iso-surfaces of CT volumes come with millions of small
// triangles; every later step (booleans, picking, rendering) is faster on a few hundred thousand.

#include <cstddef>
#include <functional>

#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria {

// Collapses edges by quadric error (Garland-Heckbert, CGAL) until at most `targetFaces` triangles
// remain, refusing collapses that would flip a face; faces that the collapses left intersecting each
// other (thin walls) are removed and their holes filled. A watertight input stays watertight.
// `progress` receives the fraction done.
TriMesh simplifyMesh(const TriMesh& mesh, std::size_t targetFaces, const std::function<void(double)>& progress = {});

}  // namespace calvaria
