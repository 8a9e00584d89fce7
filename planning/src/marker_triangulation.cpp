#include "calvaria/planning/marker_triangulation.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <fmt/format.h>

#include <list>

#include "calvaria/planning/error.hpp"

namespace calvaria {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
struct FaceNesting {
  int level = -1;  // 0 outside the border, 1 inside
};
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using FaceBase = CGAL::Constrained_triangulation_face_base_2<Kernel, CGAL::Triangulation_face_base_with_info_2<FaceNesting, Kernel>>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::No_constraint_intersection_tag>;

// Flood fill from the infinite face: crossing a constrained edge enters the next nesting level.
void markNesting(Cdt& cdt) {
  for (Cdt::Face_handle face : cdt.all_face_handles()) face->info().level = -1;
  std::list<Cdt::Edge> border;
  auto fill = [&](Cdt::Face_handle start, int level) {
    std::list<Cdt::Face_handle> queue{start};
    while (!queue.empty()) {
      Cdt::Face_handle face = queue.front();
      queue.pop_front();
      if (face->info().level != -1) continue;
      face->info().level = level;
      for (int i = 0; i < 3; ++i) {
        Cdt::Face_handle next = face->neighbor(i);
        if (next->info().level != -1) continue;
        if (cdt.is_constrained(Cdt::Edge(face, i)))
          border.emplace_back(face, i);
        else
          queue.push_back(next);
      }
    }
  };
  fill(cdt.infinite_face(), 0);
  while (!border.empty()) {
    const Cdt::Edge edge = border.front();
    border.pop_front();
    Cdt::Face_handle next = edge.first->neighbor(edge.second);
    if (next->info().level == -1) fill(next, edge.first->info().level + 1);
  }
}

}  // namespace

MarkerSurface triangulateMarkers(const std::vector<ImplantMarker>& placed, const Eigen::MatrixX3d& positions,
                                 const DefectPatch& patch) {
  MarkerSurface surface;
  while (surface.borderCount < static_cast<int>(placed.size()) && placed[static_cast<std::size_t>(surface.borderCount)].kind == MarkerKind::Edge)
    ++surface.borderCount;
  const std::string sideName = placed.empty() ? "implant" : markerSideName(placed.front().side);
  if (surface.borderCount < 3)
    throw Error(fmt::format("implant {} surface: needs at least 3 edge markers around the defect, has {}", sideName,
                            surface.borderCount));

  Cdt cdt;
  std::vector<Cdt::Vertex_handle> handles;
  for (std::size_t i = 0; i < placed.size(); ++i) {
    const Eigen::Vector2d q = patch.flatten(placed[i].position);
    const std::size_t before = cdt.number_of_vertices();
    Cdt::Vertex_handle handle = cdt.insert(Kernel::Point_2(q.x(), q.y()));
    if (cdt.number_of_vertices() == before)
      throw Error(fmt::format("implant markers {} and {} lie on the same spot of the {} surface",
                              placed[static_cast<std::size_t>(handle->info())].id, placed[i].id, sideName));
    handle->info() = static_cast<int>(i);
    handles.push_back(handle);
  }
  try {
    for (int k = 0; k < surface.borderCount; ++k)
      cdt.insert_constraint(handles[static_cast<std::size_t>(k)], handles[static_cast<std::size_t>((k + 1) % surface.borderCount)]);
  } catch (const CGAL::Failure_exception&) {
    throw Error(fmt::format("implant {} surface: its edge markers, in order, make a border that crosses itself", sideName));
  }
  markNesting(cdt);
  std::vector<bool> used(placed.size(), false);
  std::vector<int> faces;
  for (Cdt::Face_handle face : cdt.finite_face_handles()) {
    if (face->info().level % 2 != 1) continue;
    for (int k = 0; k < 3; ++k) {
      const int v = face->vertex(k)->info();
      faces.push_back(v);
      used[static_cast<std::size_t>(v)] = true;
    }
  }
  for (std::size_t i = static_cast<std::size_t>(surface.borderCount); i < placed.size(); ++i)
    if (!used[i]) throw Error(fmt::format("implant marker {} lies outside the border of the {} surface", placed[i].id, sideName));
  if (faces.empty()) throw Error(fmt::format("implant {} surface: its border encloses no area", sideName));
  surface.mesh.V = positions;
  surface.mesh.F = Eigen::Map<const Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>>(faces.data(), static_cast<Eigen::Index>(faces.size() / 3), 3);
  return surface;
}

}  // namespace calvaria
