#pragma once
// A 2D constrained Delaunay triangulation (CGAL) whose faces know how deeply they are nested in the
// constrained loops: faces at an odd level lie inside the region the loops bound, so one
// triangulation fills a polygon with holes (an implant's marker patch, a cut face between the outer
// and inner table of the skull). Vertices carry an index back into the caller's points.

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

namespace calvaria {

namespace nested_cdt {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
struct FaceNesting {
  int level = -1;  // 0 outside every loop, 1 inside one, 2 inside a hole of it, …
};
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using FaceBase = CGAL::Constrained_triangulation_face_base_2<Kernel, CGAL::Triangulation_face_base_with_info_2<FaceNesting, Kernel>>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
}  // namespace nested_cdt

// Constraints that cross throw CGAL::Failure_exception rather than adding points.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<nested_cdt::Kernel, nested_cdt::Tds, CGAL::No_constraint_intersection_tag>;

// Flood fill from the infinite face: crossing a constrained edge enters the next nesting level.
void markNesting(Cdt& cdt);

}  // namespace calvaria
