#include "calvaria/planning/geometry/nested_cdt.hpp"

#include <list>

namespace calvaria {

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

}  // namespace calvaria
