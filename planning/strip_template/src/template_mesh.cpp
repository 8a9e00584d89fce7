#include "calvaria/planning/strip_template/template_mesh.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/geometry/nested_cdt.hpp"
#include "calvaria/planning/mesh/mesh_repair.hpp"
#include "calvaria/planning/strip_template/template_unfolding.hpp"

namespace calvaria {
namespace {

// One region to triangulate: three curves from one end of it to the other, as points on the bone
// with their places on the pattern.
struct RegionCurve {
  Polyline points;
  std::vector<Eigen::Vector2d> flat;
};
using Region = std::array<RegionCurve, 3>;  // by StripLine

RegionCurve curvePart(const RegionCurve& curve, double from, double to) {
  const std::vector<double> s = arcLengths(curve.points);
  RegionCurve part;
  const auto add = [&](double at) {
    part.points.push_back(pointAtArcLength(curve.points, at));
    // The pattern is linear in arc length along each line.
    const double t = s.back() > 0.0 ? at / s.back() : 0.0;
    part.flat.push_back(curve.flat.front() + t * (curve.flat.back() - curve.flat.front()));
  };
  add(from);
  for (std::size_t k = 0; k < s.size(); ++k)
    if (s[k] > from && s[k] < to) part.points.push_back(curve.points[k]), part.flat.push_back(curve.flat[k]);
  add(to);
  return part;
}

// Adds `p`, a point on one of the curve's segments, as a vertex of it.
void insertPoint(RegionCurve& curve, const Eigen::Vector3d& p) {
  const double at = arcPosition(curve.points, p);
  const std::vector<double> s = arcLengths(curve.points);
  const auto after = std::upper_bound(s.begin(), s.end(), at);
  if (after == s.begin() || after == s.end()) return;  // beyond an end: nothing to join
  const std::size_t k = static_cast<std::size_t>(after - s.begin());
  if ((curve.points[k - 1] - p).norm() < 1e-9 || (curve.points[k] - p).norm() < 1e-9) return;
  const double t = (at - s[k - 1]) / (s[k] - s[k - 1]);
  const Eigen::Vector2d flat = curve.flat[k - 1] + t * (curve.flat[k] - curve.flat[k - 1]);
  curve.points.insert(curve.points.begin() + static_cast<std::ptrdiff_t>(k), p);
  curve.flat.insert(curve.flat.begin() + static_cast<std::ptrdiff_t>(k), flat);
}

// A vertical strip outside the horizontal strip: from its curves' ends to where they meet the
// horizontal strip's side planes, below and above.
std::vector<Region> verticalRegions(const StripTemplate& strips, const TemplateStrip& strip, const Region& whole) {
  std::array<double, 3> lowEnd{}, highStart{};
  const double half = 0.5 * strips.stripWidthMm;
  for (std::size_t line = 0; line < 3; ++line) {
    const Polyline& points = whole[line].points;
    const std::vector<double> heights = heightsAbove(points, strips.mainPlane);
    const double crossing = strip.crossing[line];
    // The nearest crossing of each side plane before and after the main plane's.
    lowEnd[line] = 0.0, highStart[line] = polylineLength(points);
    for (double s : levelCrossings(points, heights, -half))
      if (s <= crossing) lowEnd[line] = std::max(lowEnd[line], s);
    for (double s : levelCrossings(points, heights, half))
      if (s >= crossing) highStart[line] = std::min(highStart[line], s);
  }
  std::vector<Region> regions;
  constexpr double kShortestPartMm = 0.1;
  Region below, above;
  bool belowKept = true, aboveKept = true;
  for (std::size_t line = 0; line < 3; ++line) {
    belowKept = belowKept && lowEnd[line] > kShortestPartMm;
    aboveKept = aboveKept && polylineLength(whole[line].points) - highStart[line] > kShortestPartMm;
  }
  if (belowKept) {
    for (std::size_t line = 0; line < 3; ++line) below[line] = curvePart(whole[line], 0.0, lowEnd[line]);
    regions.push_back(std::move(below));
  }
  if (aboveKept) {
    for (std::size_t line = 0; line < 3; ++line) above[line] = curvePart(whole[line], highStart[line], polylineLength(whole[line].points));
    regions.push_back(std::move(above));
  }
  return regions;
}

void triangulateRegion(const Region& region, const std::string& stripId, std::vector<Eigen::Vector3d>& vertices,
                       std::vector<Eigen::Vector3i>& faces) {
  const RegionCurve &centre = region[kCentreLine], &low = region[kLowSideLine], &high = region[kHighSideLine];
  const auto indexOf = [&](const Eigen::Vector3d& p) {
    vertices.push_back(p);
    return static_cast<int>(vertices.size() - 1);
  };
  // The outline: one end's three points, up one side, the other end's three, back down the other.
  std::vector<std::pair<Cdt::Point, int>> ring;
  const auto addPoint = [&](const RegionCurve& curve, std::size_t k) {
    ring.emplace_back(Cdt::Point(curve.flat[k].x(), curve.flat[k].y()), indexOf(curve.points[k]));
  };
  addPoint(centre, 0);
  for (std::size_t k = 0; k < high.points.size(); ++k) addPoint(high, k);
  addPoint(centre, centre.points.size() - 1);
  for (std::size_t k = low.points.size(); k-- > 0;) addPoint(low, k);

  Cdt cdt;
  std::vector<Cdt::Vertex_handle> handles;
  for (const auto& [point, index] : ring) {
    Cdt::Vertex_handle handle = cdt.insert(point);
    handle->info() = index;
    handles.push_back(handle);
  }
  try {
    for (std::size_t k = 0; k < handles.size(); ++k) {
      Cdt::Vertex_handle a = handles[k], b = handles[(k + 1) % handles.size()];
      if (a != b) cdt.insert_constraint(a, b);
    }
  } catch (const CGAL::Failure_exception&) {
    throw Error(fmt::format("strip {}: its outline crosses itself on the flat pattern; move its points", stripId));
  }
  for (std::size_t k = 1; k + 1 < centre.points.size(); ++k) {
    Cdt::Vertex_handle handle = cdt.insert(Cdt::Point(centre.flat[k].x(), centre.flat[k].y()));
    handle->info() = indexOf(centre.points[k]);
  }
  markNesting(cdt);
  for (Cdt::Face_handle face : cdt.finite_face_handles())
    if (face->info().level % 2 == 1)
      faces.emplace_back(face->vertex(0)->info(), face->vertex(1)->info(), face->vertex(2)->info());
}

}  // namespace

TriMesh stripTemplateMesh(const StripTemplate& strips) {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> faces;
  Region horizontal;
  std::vector<std::pair<std::string, Region>> verticalParts;
  for (const TemplateStrip& strip : strips.strips) {
    Region whole;
    for (const StripLine line : {kCentreLine, kLowSideLine, kHighSideLine}) whole[line] = {strip.lines[line], flatPoints(strips, strip, line)};
    if (strip.kind == StripKind::Horizontal) horizontal = std::move(whole);
    else
      for (Region& part : verticalRegions(strips, strip, whole)) verticalParts.emplace_back(strip.id, std::move(part));
  }
  // Where a vertical part meets the horizontal strip, its ends lie on the horizontal strip's side
  // curves: they become vertices of those curves too, so that the strips join into one mesh.
  for (const auto& [id, part] : verticalParts)
    for (const RegionCurve& curve : part) {
      for (const Eigen::Vector3d& end : {curve.points.front(), curve.points.back()}) {
        const double offset = strips.mainPlane.signedDistance(end);
        if (std::abs(std::abs(offset) - 0.5 * strips.stripWidthMm) > 1e-6) continue;  // the segment's border
        insertPoint(horizontal[offset < 0.0 ? kLowSideLine : kHighSideLine], end);
      }
    }
  triangulateRegion(horizontal, strips.mainStrip().id, vertices, faces);
  for (const auto& [id, part] : verticalParts) triangulateRegion(part, id, vertices, faces);
  TriMesh mesh;
  mesh.V.resize(static_cast<Eigen::Index>(vertices.size()), 3);
  for (std::size_t k = 0; k < vertices.size(); ++k) mesh.V.row(static_cast<Eigen::Index>(k)) = vertices[k].transpose();
  mesh.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t k = 0; k < faces.size(); ++k) mesh.F.row(static_cast<Eigen::Index>(k)) = faces[k].transpose();
  // The strips' shared points, and the points the triangulations merged.
  mesh = weldVertices(mesh, 1e-6).mesh;
  removeUnusedVertices(mesh);
  return mesh;
}

}  // namespace calvaria
