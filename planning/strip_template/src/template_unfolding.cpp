#include "calvaria/planning/strip_template/template_unfolding.hpp"

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

#include "calvaria/planning/common/error.hpp"

namespace calvaria {
namespace {

namespace bg = boost::geometry;
using FlatPoint = bg::model::d2::point_xy<double>;
using FlatPolygon = bg::model::polygon<FlatPoint, false>;  // counter-clockwise, closed
using FlatRegion = bg::model::multi_polygon<FlatPolygon>;

// The offset of each line from its strip's centre, across the strip, by StripLine.
double acrossOffset(const StripTemplate& strips, StripLine line) {
  const double half = 0.5 * strips.stripWidthMm;
  return line == kCentreLine ? 0.0 : (line == kLowSideLine ? -half : half);
}

double signedArea(const std::vector<Eigen::Vector2d>& ring) {
  double twice = 0.0;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const Eigen::Vector2d& a = ring[k];
    const Eigen::Vector2d& b = ring[(k + 1) % ring.size()];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * twice;
}

FlatPolygon polygonOf(const std::vector<Eigen::Vector2d>& ring) {
  FlatPolygon polygon;
  for (const Eigen::Vector2d& p : ring) bg::append(polygon.outer(), FlatPoint(p.x(), p.y()));
  bg::correct(polygon);  // closes the ring and makes it counter-clockwise
  return polygon;
}

std::vector<Eigen::Vector2d> ringOf(const bg::model::ring<FlatPoint, false>& ring) {
  std::vector<Eigen::Vector2d> points;
  for (const FlatPoint& p : ring) points.emplace_back(p.x(), p.y());
  if (points.size() > 1 && points.front() == points.back()) points.pop_back();
  return points;
}

}  // namespace

std::vector<Eigen::Vector2d> flatPoints(const StripTemplate& strips, const TemplateStrip& strip, StripLine line) {
  const Polyline& points = strip.lines[static_cast<std::size_t>(line)];
  const std::vector<double> s = arcLengths(points);
  std::vector<Eigen::Vector2d> flat;
  flat.reserve(points.size());
  if (strip.kind == StripKind::Horizontal) {
    // A side line starts where its first point falls along the main curve.
    const double start = line == kCentreLine ? 0.0 : arcPosition(strip.lines[kCentreLine], points.front());
    for (double along : s) flat.emplace_back(start + along, acrossOffset(strips, line));
  } else {
    const double x = strip.mainPosition + acrossOffset(strips, line);
    for (double along : s) flat.emplace_back(x, along - strip.crossing[static_cast<std::size_t>(line)]);
  }
  return flat;
}

FlatPattern unfoldTemplate(const StripTemplate& strips) {
  FlatPattern pattern;
  FlatRegion region;
  for (const TemplateStrip& strip : strips.strips) {
    FlatStrip flat;
    flat.id = strip.id;
    for (const StripLine line : {kCentreLine, kLowSideLine, kHighSideLine}) {
      const std::vector<Eigen::Vector2d> points = flatPoints(strips, strip, line);
      FlatLine& drawn = flat.lines[static_cast<std::size_t>(line)];
      drawn.start = points.front(), drawn.end = points.back();
      drawn.curveLengthMm = polylineLength(strip.lines[static_cast<std::size_t>(line)]);
      for (const Eigen::Vector2d& p : points) pattern.bounds.extend(p);
    }
    const FlatLine &centre = flat.lines[kCentreLine], &low = flat.lines[kLowSideLine], &high = flat.lines[kHighSideLine];
    flat.outline = {low.start, centre.start, high.start, high.end, centre.end, low.end};
    if (signedArea(flat.outline) < 0.0) std::reverse(flat.outline.begin(), flat.outline.end());
    // The id goes on the strip's centre, away from the crossing for a vertical strip.
    flat.labelPosition = strip.kind == StripKind::Horizontal ? Eigen::Vector2d(0.15 * centre.end.x(), 0.0)
                                                              : Eigen::Vector2d(centre.end.x(), 0.5 * (centre.end.y() + 0.5 * strips.stripWidthMm));
    FlatRegion joined;
    bg::union_(region, polygonOf(flat.outline), joined);
    region = std::move(joined);
    pattern.strips.push_back(std::move(flat));
  }
  for (const FlatPolygon& polygon : region) pattern.cutOutline.push_back(ringOf(polygon.outer()));
  for (const FlatPolygon& polygon : region)
    for (const auto& hole : polygon.inners()) pattern.cutOutline.push_back(ringOf(hole));
  return pattern;
}

}  // namespace calvaria
