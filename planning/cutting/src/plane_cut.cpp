#include "calvaria/planning/cutting/plane_cut.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <optional>
#include <unordered_map>

#include "calvaria/planning/common/error.hpp"
#include "solid_parts.hpp"
#include "calvaria/planning/geometry/nested_cdt.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"

namespace calvaria {
namespace {

// No vertex may lie closer to the plane than this (mm): a cut point that close to a corner would
// make a sliver of no area.
constexpr double kClearance = 1e-7;
constexpr int kShiftTries = 40;

// A mesh of the given corners and faces.
TriMesh meshOf(const std::vector<Eigen::Vector3d>& points, const std::vector<std::array<int, 3>>& faces) {
  TriMesh out;
  out.V.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t v = 0; v < points.size(); ++v) out.V.row(static_cast<Eigen::Index>(v)) = points[v];
  out.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k) out.F(static_cast<Eigen::Index>(f), k) = faces[f][static_cast<std::size_t>(k)];
  return out;
}

// The side a cut makes: its faces (old vertices and cut points by their own numbering, resolved at
// the end) and the cut edges on its boundary, directed as its faces run them.
struct SideBuilder {
  std::vector<int> vertexOfOld;  // old vertex → this side's vertex, or -1
  std::vector<int> vertexOfCut;  // cut point → this side's vertex, or -1
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 3>> faces;
  std::vector<std::pair<int, int>> cutEdges;  // cut point → cut point

  int oldVertex(const TriMesh& mesh, int v) {
    int& mine = vertexOfOld[static_cast<std::size_t>(v)];
    if (mine < 0) mine = static_cast<int>(points.size()), points.emplace_back(mesh.V.row(v));
    return mine;
  }
  int cutPoint(const std::vector<Eigen::Vector3d>& cutPoints, int c) {
    if (static_cast<std::size_t>(c) >= vertexOfCut.size()) vertexOfCut.resize(static_cast<std::size_t>(c) + 1, -1);
    int& mine = vertexOfCut[static_cast<std::size_t>(c)];
    if (mine < 0) mine = static_cast<int>(points.size()), points.push_back(cutPoints[static_cast<std::size_t>(c)]);
    return mine;
  }
  TriMesh mesh() const { return meshOf(points, faces); }
};

// The shift along the normal (0 when possible) that keeps every vertex kClearance off the plane.
double clearShift(const Eigen::VectorXd& distance) {
  for (int attempt = 0; attempt <= kShiftTries; ++attempt) {
    // 0, +2, -2, +4, -4, … clearances: a micrometre at most over all tries.
    const double shift = (attempt % 2 == 1 ? 1.0 : -1.0) * 2.0 * kClearance * ((attempt + 1) / 2);
    if (((distance.array() - shift).abs() >= kClearance).all()) return shift;
  }
  throw Error("plane cut: too many vertices lie on the plane to move it clear of them");
}

// The cut face as triangles over the cut points, oriented with normal +n (the below side's cap).
// Returns false when the loops touch or cross in the plane (CGAL found it), so that the caller tries
// a slightly moved plane.
bool capTriangles(const std::vector<Eigen::Vector3d>& cutPoints, const std::vector<std::pair<int, int>>& belowEdges,
                  const Plane& plane, std::vector<std::array<int, 3>>& triangles) {
  const Eigen::Vector3d& n = plane.normal;
  const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);  // u × v = n: counter-clockwise in (u, v) faces +n
  Cdt cdt;
  std::vector<Cdt::Vertex_handle> handles(cutPoints.size());
  for (std::size_t c = 0; c < cutPoints.size(); ++c) {
    const Eigen::Vector3d q = cutPoints[c] - plane.point;
    const std::size_t before = cdt.number_of_vertices();
    handles[c] = cdt.insert(Cdt::Point(q.dot(u), q.dot(v)));
    if (cdt.number_of_vertices() == before) return false;  // two cut points on the same spot
    handles[c]->info() = static_cast<int>(c);
  }
  try {
    for (const auto& [from, to] : belowEdges) cdt.insert_constraint(handles[static_cast<std::size_t>(from)], handles[static_cast<std::size_t>(to)]);
  } catch (const CGAL::Failure_exception&) {
    return false;
  }
  if (cdt.number_of_vertices() != cutPoints.size()) return false;
  markNesting(cdt);
  triangles.clear();
  for (Cdt::Face_handle face : cdt.finite_face_handles())
    if (face->info().level % 2 == 1)
      triangles.push_back({face->vertex(0)->info(), face->vertex(1)->info(), face->vertex(2)->info()});
  return true;
}

double triangleArea(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return 0.5 * (b - a).cross(c - a).norm();
}

// One attempt at the split with the plane as given (already clear of the vertices).
std::optional<PlaneSplit> splitClear(const TriMesh& mesh, const Plane& plane, const Eigen::VectorXd& distance) {
  const auto vertexCount = static_cast<std::size_t>(mesh.V.rows());
  SideBuilder below, above;
  below.vertexOfOld.assign(vertexCount, -1);
  above.vertexOfOld.assign(vertexCount, -1);
  std::vector<Eigen::Vector3d> cutPoints;
  std::unordered_map<std::uint64_t, int> cutOfEdge;
  const auto cutPointOn = [&](int a, int b) {
    const std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::uint32_t(std::max(a, b));
    const auto [where, inserted] = cutOfEdge.try_emplace(key, static_cast<int>(cutPoints.size()));
    if (inserted) {
      // From the lower-numbered end, so that both faces of the edge get the very same point.
      const int p = std::min(a, b), q = std::max(a, b);
      const double t = distance(p) / (distance(p) - distance(q));
      cutPoints.push_back(Eigen::Vector3d(mesh.V.row(p)) + t * (Eigen::Vector3d(mesh.V.row(q)) - Eigen::Vector3d(mesh.V.row(p))));
    }
    return where->second;
  };

  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    std::array<int, 3> corner{mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2)};
    std::array<bool, 3> up{};
    for (int k = 0; k < 3; ++k) up[static_cast<std::size_t>(k)] = distance(corner[static_cast<std::size_t>(k)]) > 0.0;
    const int upCount = up[0] + up[1] + up[2];
    if (upCount == 0 || upCount == 3) {
      SideBuilder& side = upCount == 3 ? above : below;
      side.faces.push_back({side.oldVertex(mesh, corner[0]), side.oldVertex(mesh, corner[1]), side.oldVertex(mesh, corner[2])});
      continue;
    }
    // Rotate so that corner 0 is alone on its side (keeps the face's orientation).
    const bool loneUp = upCount == 1;
    while (up[0] != loneUp) std::rotate(corner.begin(), corner.begin() + 1, corner.end()), std::rotate(up.begin(), up.begin() + 1, up.end());
    const int a = corner[0], b = corner[1], c = corner[2];
    const int ab = cutPointOn(a, b), ac = cutPointOn(a, c);
    SideBuilder& lone = loneUp ? above : below;
    SideBuilder& pair = loneUp ? below : above;
    lone.faces.push_back({lone.oldVertex(mesh, a), lone.cutPoint(cutPoints, ab), lone.cutPoint(cutPoints, ac)});
    lone.cutEdges.emplace_back(ab, ac);
    const int pab = pair.cutPoint(cutPoints, ab), pac = pair.cutPoint(cutPoints, ac);
    pair.faces.push_back({pab, pair.oldVertex(mesh, b), pair.oldVertex(mesh, c)});
    pair.faces.push_back({pab, pair.oldVertex(mesh, c), pac});
    pair.cutEdges.emplace_back(ac, ab);
  }

  PlaneSplit split;
  if (!cutPoints.empty()) {
    std::vector<std::array<int, 3>> cap;
    if (!capTriangles(cutPoints, below.cutEdges, plane, cap)) return std::nullopt;
    // Watertightness by construction: every cut edge of the below side must be closed by a cap
    // triangle running it the other way. Anything else (the cut loops were not simple) is refused.
    std::unordered_map<std::uint64_t, int> capEdges;
    for (const auto& t : cap)
      for (int k = 0; k < 3; ++k)
        ++capEdges[(std::uint64_t(std::uint32_t(t[static_cast<std::size_t>(k)])) << 32) | std::uint32_t(t[static_cast<std::size_t>((k + 1) % 3)])];
    for (const auto& [from, to] : below.cutEdges)
      if (capEdges[(std::uint64_t(std::uint32_t(to)) << 32) | std::uint32_t(from)] != 1) return std::nullopt;
    for (const auto& t : cap) {
      below.faces.push_back({below.cutPoint(cutPoints, t[0]), below.cutPoint(cutPoints, t[1]), below.cutPoint(cutPoints, t[2])});
      above.faces.push_back({above.cutPoint(cutPoints, t[0]), above.cutPoint(cutPoints, t[2]), above.cutPoint(cutPoints, t[1])});
      split.capArea += triangleArea(cutPoints[static_cast<std::size_t>(t[0])], cutPoints[static_cast<std::size_t>(t[1])],
                                    cutPoints[static_cast<std::size_t>(t[2])]);
    }
  }
  split.below = below.mesh();
  split.above = above.mesh();
  return split;
}

// The split of a mesh known to be watertight (the caller's input, checked once, or a piece an
// earlier split made, watertight by construction).
PlaneSplit splitWatertight(const TriMesh& closed, const Plane& plane) {
  if (!plane.point.allFinite() || !plane.normal.allFinite() || plane.normal.norm() < 1e-12)
    throw Error("plane cut: the plane has a non-finite point or no normal");
  const Plane unit{plane.point, plane.normal.normalized()};
  const Eigen::VectorXd distance = (closed.V.rowwise() - unit.point.transpose()) * unit.normal;
  double shift = clearShift(distance);
  for (int attempt = 0; attempt < kShiftTries; ++attempt) {
    const Plane moved{unit.point + shift * unit.normal, unit.normal};
    if (std::optional<PlaneSplit> split = splitClear(closed, moved, distance.array() - shift)) {
      split->planeShift = shift;
      return std::move(*split);
    }
    // The loops touched on the plane: move it a little further (still within a micrometre and a half).
    shift = clearShift(distance.array() - 5.0 * kClearance * (attempt + 1)) + 5.0 * kClearance * (attempt + 1);
  }
  throw Error("plane cut: the cut face could not be capped; the mesh intersects itself where the plane cuts it");
}

}  // namespace

PlaneSplit splitByPlane(const TriMesh& closed, const Plane& plane) {
  if (!isWatertight(closed)) throw Error("plane cut: the mesh is not watertight (closed, manifold and consistently oriented)");
  return splitWatertight(closed, plane);
}

PieceCut cutPieceByPlane(const TriMesh& piece, const Plane& given, double kerfMm) {
  const Plane plane{given.point, given.normal.normalized()};
  const double half = 0.5 * kerfMm;
  // Without a kerf one split gives both sides; with one, the piece is split at either face of the
  // saw blade and what lies between is the kerf.
  PlaneSplit low = splitWatertight(piece, Plane{plane.point - half * plane.normal, plane.normal});
  std::optional<PlaneSplit> high;
  if (half > 0.0) high = splitWatertight(piece, Plane{plane.point + half * plane.normal, plane.normal});
  const TriMesh& above = high ? high->above : low.above;
  PieceCut cut;
  cut.capArea = high ? 0.5 * (low.capArea + high->capArea) : low.capArea;
  if (high) cut.kerfVolume = signedVolume(piece) - signedVolume(low.below) - signedVolume(above);
  cut.parts = solidParts(low.below);
  for (TriMesh& part : solidParts(above)) cut.parts.push_back(std::move(part));
  return cut;
}

}  // namespace calvaria
