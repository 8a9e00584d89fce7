#include "calvaria/planning/strip_template/strip_template.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/cutting/plane_section.hpp"
#include "calvaria/planning/geometry/plane_fit.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"

namespace calvaria {
namespace {

// A main plane whose normal leans less than this towards the head's top or bottom stands upright:
// its strips keep the order of the points.
constexpr double kLevelPlaneZ = 0.1;

std::string pointText(const Eigen::Vector3d& p) { return fmt::format("({:.1f}, {:.1f}, {:.1f})", p.x(), p.y(), p.z()); }

// The open section curve of `plane` that passes nearest `near`; nullopt when the plane misses the
// surface. Throws when the nearest one is a closed loop: a strip needs a curve from border to border.
std::optional<Polyline> sectionCurveNear(const TriMesh& surface, const Plane& plane, const Eigen::Vector3d& near,
                                         const std::string& what) {
  PlaneSection section = planeSection(surface, plane);
  SectionCurve* best = nullptr;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (SectionCurve& curve : section.curves) {
    const double distance = distanceToPolyline(curve.points, near);
    if (distance < bestDistance) bestDistance = distance, best = &curve;
  }
  if (!best) return std::nullopt;
  if (best->closed)
    throw Error(fmt::format("{} cuts the segment's outer surface in a closed loop; a strip needs a curve that ends at the segment's border", what));
  return std::move(best->points);
}

// Turns `line` so that it runs the way `direction` points (its ends compared).
void orientAlong(Polyline& line, const Eigen::Vector3d& direction) {
  if ((line.back() - line.front()).dot(direction) < 0.0) std::reverse(line.begin(), line.end());
}

struct MainCurve {
  Plane plane;
  double rmsMm = 0.0;
  Polyline curve;
};

MainCurve mainCurveThrough(const TriMesh& surface, const SurfaceIndex& index, std::span<const Eigen::Vector3d> mainPoints) {
  if (mainPoints.size() < 2) throw Error(fmt::format("the main cutting plane needs at least two points on the segment, not {}", mainPoints.size()));
  const Eigen::MatrixX3d normals = faceNormals(surface);
  std::vector<Eigen::Vector3d> points, pointNormals;
  Eigen::Vector3d meanNormal = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < mainPoints.size(); ++k) {
    if (!mainPoints[k].allFinite()) throw Error(fmt::format("main point {} is not a number", k + 1));
    const std::optional<SurfacePoint> on = index.closestPoint(mainPoints[k], kTemplatePointToleranceMm);
    if (!on)
      throw Error(fmt::format("main point {} {} lies more than {:g} mm off the segment's outer surface", k + 1, pointText(mainPoints[k]),
                              kTemplatePointToleranceMm));
    points.push_back(on->point);
    pointNormals.push_back(normals.row(on->face).transpose());
    meanNormal += pointNormals.back();
  }
  const std::optional<PerpendicularPlaneFit> fit = fitPerpendicularPlane(points, pointNormals);
  if (!fit) throw Error("the main points lie on one spot, or the bone's normals at them cancel out: no main cutting plane through them");
  MainCurve main{fit->plane, fit->rmsDistanceMm, {}};
  // "Up" is chosen so that (along the curve) × up is the bone's outward normal: the flat pattern,
  // drawn with the curve to the right and up upwards, shows the template as seen from outside.
  Eigen::Vector3d along = points.back() - points.front();
  if (along.cross(main.plane.normal).dot(meanNormal) < 0.0) main.plane.normal = -main.plane.normal;
  // Printed right side up: where "up" can point to the top of the head (LPS +z), it does, and the
  // curve then runs from the last point to the first.
  if (main.plane.normal.z() < -kLevelPlaneZ) main.plane.normal = -main.plane.normal, along = -along;
  std::optional<Polyline> curve = sectionCurveNear(surface, main.plane, points.front(), "the main cutting plane");
  if (!curve) throw Error("the main cutting plane misses the segment");
  main.curve = std::move(*curve);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double off = distanceToPolyline(main.curve, points[k]);
    if (off > kOffCurveToleranceMm)
      throw Error(fmt::format("main point {} lies {:.1f} mm from the main intersection curve: the points do not lie near one plane "
                              "perpendicular to the bone (rms {:.1f} mm)",
                              k + 1, off, fit->rmsDistanceMm));
  }
  orientAlong(main.curve, along);
  return main;
}

// The curve of a plane parallel to `plane` at `offset`, nearest `near`, turned along `direction`.
Polyline sideCurve(const TriMesh& surface, const Plane& plane, double offset, const Eigen::Vector3d& near, const Eigen::Vector3d& direction,
                   const std::string& what, double stripWidth) {
  const Plane side{plane.point + offset * plane.normal, plane.normal};
  std::optional<Polyline> curve = sectionCurveNear(surface, side, near + offset * plane.normal, what);
  if (!curve || distanceToPolyline(*curve, near) > stripWidth + kTemplatePointToleranceMm)
    throw Error(fmt::format("{}: the segment ends within {:g} mm of its centre line; make the strips narrower than {:g} mm", what,
                            std::abs(offset), stripWidth));
  orientAlong(*curve, direction);
  return std::move(*curve);
}

TemplateStrip horizontalStrip(const TriMesh& surface, const MainCurve& main, double width) {
  TemplateStrip strip;
  strip.id = "H";
  strip.kind = StripKind::Horizontal;
  strip.plane = main.plane;
  const Eigen::Vector3d along = main.curve.back() - main.curve.front();
  const Eigen::Vector3d middle = pointAtArcLength(main.curve, 0.5 * polylineLength(main.curve));
  strip.lines[kCentreLine] = main.curve;
  strip.lines[kLowSideLine] = sideCurve(surface, main.plane, -0.5 * width, middle, along, "strip H, below the main curve", width);
  strip.lines[kHighSideLine] = sideCurve(surface, main.plane, 0.5 * width, middle, along, "strip H, above the main curve", width);
  return strip;
}

TemplateStrip verticalStrip(const TriMesh& surface, const MainCurve& main, double position, double width, const std::string& id) {
  TemplateStrip strip;
  strip.id = id;
  strip.kind = StripKind::Vertical;
  strip.mainPosition = position;
  const Eigen::Vector3d centre = pointAtArcLength(main.curve, position);
  Eigen::Vector3d tangent = directionAtArcLength(main.curve, position, width);
  tangent = (tangent - tangent.dot(main.plane.normal) * main.plane.normal).normalized();
  strip.plane = Plane{centre, tangent};
  const Eigen::Vector3d up = main.plane.normal;
  const std::string what = "strip " + id;
  std::optional<Polyline> centreLine = sectionCurveNear(surface, strip.plane, centre, "the cross-plane of " + what);
  if (!centreLine) throw Error(fmt::format("{}: its cross-plane misses the segment", what));
  orientAlong(*centreLine, up);
  strip.lines[kCentreLine] = std::move(*centreLine);
  strip.lines[kLowSideLine] =
      sideCurve(surface, strip.plane, -0.5 * width, pointAtArcLength(main.curve, position - 0.5 * width), up, what + ", towards the main curve's start", width);
  strip.lines[kHighSideLine] =
      sideCurve(surface, strip.plane, 0.5 * width, pointAtArcLength(main.curve, position + 0.5 * width), up, what + ", towards the main curve's end", width);
  for (int line = 0; line < 3; ++line) {
    const Polyline& points = strip.lines[static_cast<std::size_t>(line)];
    const std::vector<double> crossings = levelCrossings(points, heightsAbove(points, main.plane), 0.0);
    if (crossings.empty())
      throw Error(fmt::format("{}: one of its curves does not reach the main curve; move the cross point away from the segment's border", what));
    // Of several crossings (a wavy border), the one nearest the main curve's point.
    const double sideOffset[3] = {0.0, -0.5 * width, 0.5 * width};  // by StripLine
    const Eigen::Vector3d onMain = pointAtArcLength(main.curve, position + sideOffset[line]);
    double best = crossings.front(), bestDistance = std::numeric_limits<double>::infinity();
    for (double s : crossings) {
      const double distance = (pointAtArcLength(points, s) - onMain).norm();
      if (distance < bestDistance) bestDistance = distance, best = s;
    }
    strip.crossing[static_cast<std::size_t>(line)] = best;
  }
  return strip;
}

}  // namespace

StripTemplate makeStripTemplate(const TriMesh& surface, std::span<const Eigen::Vector3d> mainPoints,
                                std::span<const Eigen::Vector3d> crossPoints, const StripTemplateOptions& options) {
  const double width = options.stripWidthMm;
  if (!(width > 0.0) || !std::isfinite(width)) throw Error(fmt::format("the strip width must be a positive number of mm, not {}", width));
  if (surface.empty()) throw Error("the segment has no outer surface to draw a template on");
  const SurfaceIndex index(surface);
  const MainCurve main = mainCurveThrough(surface, index, mainPoints);
  const double mainLength = polylineLength(main.curve);

  StripTemplate result;
  result.mainPlane = main.plane;
  result.mainPlaneRmsMm = main.rmsMm;
  result.stripWidthMm = width;
  result.strips.push_back(horizontalStrip(surface, main, width));

  std::vector<double> positions;
  for (std::size_t k = 0; k < crossPoints.size(); ++k) {
    if (!crossPoints[k].allFinite()) throw Error(fmt::format("cross point {} is not a number", k + 1));
    const double off = distanceToPolyline(main.curve, crossPoints[k]);
    if (off > kOffCurveToleranceMm)
      throw Error(fmt::format("cross point {} {} lies {:.1f} mm from the main intersection curve (at most {:g} mm)", k + 1,
                              pointText(crossPoints[k]), off, kOffCurveToleranceMm));
    const double s = arcPosition(main.curve, crossPoints[k]);
    if (s < 0.5 * width || s > mainLength - 0.5 * width)
      throw Error(fmt::format("cross point {} lies {:.1f} mm from an end of the main curve: its {:g} mm strip would run off the segment",
                              k + 1, std::min(s, mainLength - s), width));
    positions.push_back(s);
  }
  std::sort(positions.begin(), positions.end());
  for (std::size_t k = 1; k < positions.size(); ++k)
    if (positions[k] - positions[k - 1] < width)
      throw Error(fmt::format("strips V{} and V{} are {:.1f} mm apart along the main curve, closer than the strip width of {:g} mm: they would overlap",
                              k, k + 1, positions[k] - positions[k - 1], width));
  for (std::size_t k = 0; k < positions.size(); ++k)
    result.strips.push_back(verticalStrip(surface, main, positions[k], width, "V" + std::to_string(k + 1)));
  return result;
}

}  // namespace calvaria
