#include "calvaria/planning/implant/marker_triangulation.hpp"

#include <fmt/format.h>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/geometry/nested_cdt.hpp"

namespace calvaria {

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
    Cdt::Vertex_handle handle = cdt.insert(Cdt::Point(q.x(), q.y()));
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
