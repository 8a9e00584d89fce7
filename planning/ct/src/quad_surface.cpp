#include "calvaria/planning/ct/quad_surface.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/geometry/nested_cdt.hpp"

namespace calvaria {

TriMesh QuadMesh::triangulated() const {
  TriMesh mesh;
  mesh.V = V;
  mesh.F.resize(2 * Q.rows() + T.rows(), 3);
  for (Eigen::Index q = 0; q < Q.rows(); ++q) {
    const int a = Q(q, 0), b = Q(q, 1), c = Q(q, 2), d = Q(q, 3);
    if ((V.row(a) - V.row(c)).squaredNorm() <= (V.row(b) - V.row(d)).squaredNorm()) {
      mesh.F.row(2 * q) << a, b, c;
      mesh.F.row(2 * q + 1) << a, c, d;
    } else {
      mesh.F.row(2 * q) << a, b, d;
      mesh.F.row(2 * q + 1) << b, c, d;
    }
  }
  mesh.F.bottomRows(T.rows()) = T;
  return mesh;
}

std::string formatQuadObj(const QuadMesh& mesh) {
  std::string text = fmt::format("# outer bone surface: {} vertices, {} quads, {} triangles\n", mesh.V.rows(), mesh.Q.rows(), mesh.T.rows());
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) text += fmt::format("v {:.6f} {:.6f} {:.6f}\n", mesh.V(v, 0), mesh.V(v, 1), mesh.V(v, 2));
  for (Eigen::Index q = 0; q < mesh.Q.rows(); ++q)
    text += fmt::format("f {} {} {} {}\n", mesh.Q(q, 0) + 1, mesh.Q(q, 1) + 1, mesh.Q(q, 2) + 1, mesh.Q(q, 3) + 1);
  for (Eigen::Index t = 0; t < mesh.T.rows(); ++t) text += fmt::format("f {} {} {}\n", mesh.T(t, 0) + 1, mesh.T(t, 1) + 1, mesh.T(t, 2) + 1);
  return text;
}

LayerCorrespondence correspondLayers(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b,
                                      bool allowReversal) {
  const int n = static_cast<int>(a.size());
  LayerCorrespondence best;
  best.sumSquaredMm2 = std::numeric_limits<double>::infinity();
  for (const bool reversed : {false, true})
    for (int shift = 0; shift < n && (allowReversal || !reversed); ++shift) {
      double sum = 0.0;
      for (int k = 0; k < n && sum < best.sumSquaredMm2; ++k) {
        const int j = ((reversed ? shift - k : shift + k) % n + n) % n;
        sum += (a[static_cast<std::size_t>(k)] - b[static_cast<std::size_t>(j)]).squaredNorm();
      }
      if (sum < best.sumSquaredMm2) best = {shift, reversed, sum};
    }
  return best;
}

namespace {

// The top ring's inside, triangulated by CGAL's constrained Delaunay in its slice plane.
std::vector<Eigen::Vector3i> topCap(const std::vector<Eigen::Vector2d>& ring, int firstVertex) {
  Cdt cdt;
  std::vector<Cdt::Vertex_handle> handles;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    Cdt::Vertex_handle h = cdt.insert(Cdt::Point(ring[k].x(), ring[k].y()));
    h->info() = firstVertex + static_cast<int>(k);
    handles.push_back(h);
  }
  try {
    for (std::size_t k = 0; k < handles.size(); ++k) cdt.insert_constraint(handles[k], handles[(k + 1) % handles.size()]);
  } catch (const CGAL::Failure_exception&) {
    throw Error("the top contour crosses itself: its spline cannot be closed by a triangulation");
  }
  markNesting(cdt);
  std::vector<Eigen::Vector3i> triangles;
  for (auto face = cdt.finite_faces_begin(); face != cdt.finite_faces_end(); ++face)
    if (face->info().level % 2 == 1)  // CGAL's faces are counter-clockwise: up, the outside at the top
      triangles.emplace_back(face->vertex(0)->info(), face->vertex(1)->info(), face->vertex(2)->info());
  return triangles;
}

}  // namespace

QuadMesh quadSurfaceFromLayers(const std::vector<SurfaceLayer>& layers, bool closeTop) {
  if (layers.size() < 2) throw Error("an outer surface needs contours in at least two slices");
  const std::size_t n = layers.front().points.size();
  if (n < 3) throw Error("each slice's spline needs at least 3 points");
  std::vector<std::vector<Eigen::Vector3d>> rings;
  for (const SurfaceLayer& layer : layers) {
    if (layer.points.size() != n) throw Error("every slice's spline must have the same number of points");
    std::vector<Eigen::Vector3d>& ring = rings.emplace_back();
    for (const Eigen::Vector2d& p : layer.points) ring.push_back(layer.frame.lift(p));
    if (signedArea(layer.points) < 0.0) std::reverse(ring.begin(), ring.end());  // counter-clockwise, so the quads face out
  }
  // Re-index each ring so that its point k pairs with the ring below's point k.
  std::vector<std::vector<int>> order(rings.size(), std::vector<int>(n));
  for (std::size_t k = 0; k < n; ++k) order[0][k] = static_cast<int>(k);
  for (std::size_t l = 1; l < rings.size(); ++l) {
    std::vector<Eigen::Vector3d> below(n);
    for (std::size_t k = 0; k < n; ++k) below[k] = rings[l - 1][static_cast<std::size_t>(order[l - 1][k])];
    const LayerCorrespondence match = correspondLayers(below, rings[l], /*allowReversal=*/false);
    const int size = static_cast<int>(n);
    for (int k = 0; k < size; ++k)
      order[l][static_cast<std::size_t>(k)] = ((match.reversed ? match.shift - k : match.shift + k) % size + size) % size;
  }
  QuadMesh mesh;
  mesh.V.resize(static_cast<Eigen::Index>(rings.size() * n), 3);
  for (std::size_t l = 0; l < rings.size(); ++l)
    for (std::size_t k = 0; k < n; ++k) mesh.V.row(static_cast<Eigen::Index>(l * n + k)) = rings[l][k].transpose();
  const auto vertex = [&](std::size_t l, std::size_t k) { return static_cast<int>(l * n + static_cast<std::size_t>(order[l][k % n])); };
  mesh.Q.resize(static_cast<Eigen::Index>((rings.size() - 1) * n), 4);
  for (std::size_t l = 0; l + 1 < rings.size(); ++l) {
    for (std::size_t k = 0; k < n; ++k)
      mesh.Q.row(static_cast<Eigen::Index>(l * n + k)) << vertex(l, k), vertex(l, k + 1), vertex(l + 1, k + 1), vertex(l + 1, k);
  }
  if (closeTop) {
    std::vector<Eigen::Vector2d> top = layers.back().points;
    if (signedArea(top) < 0.0) std::reverse(top.begin(), top.end());  // as its ring's vertices were
    const std::vector<Eigen::Vector3i> cap = topCap(top, static_cast<int>((rings.size() - 1) * n));
    mesh.T.resize(static_cast<Eigen::Index>(cap.size()), 3);
    for (std::size_t t = 0; t < cap.size(); ++t) mesh.T.row(static_cast<Eigen::Index>(t)) = cap[t].transpose();
  }
  return mesh;
}

}  // namespace calvaria
