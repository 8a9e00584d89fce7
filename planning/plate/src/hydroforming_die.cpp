#include "calvaria/planning/plate/hydroforming_die.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/geometry/grown_polygon.hpp"
#include "calvaria/planning/geometry/thin_plate_spline.hpp"
#include "calvaria/planning/mesh/half_edge_table.hpp"
#include "calvaria/planning/mesh/mesh_repair.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"

namespace calvaria {
namespace {

constexpr double kSheetCreaseCosine = 0.7071;  // faces meeting at more than 45 degrees: the sheet's edge, not the sheet
constexpr std::size_t kDieSplineCentres = 900;  // the sheet's vertices the top's spline passes through
constexpr double kBlankPathStepMm = 1.0;
constexpr double kOutlineSlopeRadiusMm = 4.0;
constexpr double kHullSampleMm = 1.0;
constexpr double kPlateMostThicknessMm = 3.0;  // the thickest a plate may be (the plate's own limit)
constexpr double kJoinMm = 3.0;  // the spline hands over to the tangent planes over this much beyond the outline
constexpr double kHullOffEdgeMm = 0.5;  // a hull point this far outside the plate's outline spans a notch
constexpr double kTangentBlendMinMm = 1.0, kTangentBlendPerMm = 0.2;  // the tangent planes blend over 1 mm, or a fifth of the way out

void requireInRange(double value, double low, double high, const char* what) {
  if (!std::isfinite(value) || value < low || value > high) throw Error(fmt::format("die: {} of {} mm is outside {}-{} mm", what, value, low, high));
}

// The direction the plate bulges toward: the normal of the vertices' best plane, signed so that the
// middle stands higher than the border (a plate over a skull is a cap, its outside convex).
Eigen::Vector3d bulgeDirection(const TriMesh& mesh) {
  const Eigen::Vector3d centre = mesh.V.colwise().mean().transpose();
  const Eigen::MatrixX3d centred = mesh.V.rowwise() - centre.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(centred.transpose() * centred);
  Eigen::Vector3d normal = principal.eigenvectors().col(0);
  // h = a + b r²: b < 0 when the normal points out of the cap.
  Eigen::Matrix2d normalEquations = Eigen::Matrix2d::Zero();
  Eigen::Vector2d right = Eigen::Vector2d::Zero();
  for (Eigen::Index i = 0; i < centred.rows(); ++i) {
    const Eigen::Vector3d p = centred.row(i).transpose();
    const double h = normal.dot(p);
    const Eigen::Vector2d row(1.0, p.squaredNorm() - h * h);
    normalEquations += row * row.transpose();
    right += row * h;
  }
  if (normalEquations.ldlt().solve(right)(1) > 0.0) normal = -normal;
  return normal;
}

// The faces reached from `seed` across edges where neighbours turn by less than 45 degrees.
std::vector<bool> smoothSheetFrom(const TriMesh& mesh, const Eigen::MatrixX3d& normals, int seed) {
  std::vector<std::vector<int>> neighbours(std::size_t(mesh.F.rows()));
  const std::vector<detail::HalfEdge> edges = detail::sortedHalfEdges(mesh);
  detail::forEachEdge(edges, [&](std::size_t begin, std::size_t end) {
    if (end - begin != 2) return;
    const int a = edges[begin].face, b = edges[begin + 1].face;
    if (normals.row(a).dot(normals.row(b)) < kSheetCreaseCosine) return;
    neighbours[std::size_t(a)].push_back(b);
    neighbours[std::size_t(b)].push_back(a);
  });
  std::vector<bool> reached(std::size_t(mesh.F.rows()), false);
  std::vector<int> stack{seed};
  reached[std::size_t(seed)] = true;
  while (!stack.empty()) {
    const int f = stack.back();
    stack.pop_back();
    for (const int g : neighbours[std::size_t(f)])
      if (!reached[std::size_t(g)]) reached[std::size_t(g)] = true, stack.push_back(g);
  }
  return reached;
}

// The plane across the press axis: (u, v) in it, heights along the axis.
struct DieFrame {
  Eigen::Vector3d origin, u, v, axis;
  Eigen::Vector2d flatten(const Eigen::Vector3d& p) const { return {u.dot(p - origin), v.dot(p - origin)}; }
  double height(const Eigen::Vector3d& p) const { return axis.dot(p - origin); }
  Eigen::Vector3d lift(const Eigen::Vector2d& q, double h) const { return origin + q.x() * u + q.y() * v + h * axis; }
};

// The convex hull of a closed outline (counter-clockwise), with points added along its edges so that
// none is longer than `spacing`.
std::vector<Eigen::Vector2d> sampledConvexHull(const std::vector<Eigen::Vector2d>& outline, double spacing) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<Kernel::Point_2> points, hull;
  for (const Eigen::Vector2d& p : outline) points.emplace_back(p.x(), p.y());
  CGAL::convex_hull_2(points.begin(), points.end(), std::back_inserter(hull));
  std::vector<Eigen::Vector2d> sampled;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d a(hull[i].x(), hull[i].y());
    const Eigen::Vector2d b(hull[(i + 1) % hull.size()].x(), hull[(i + 1) % hull.size()].y());
    const int steps = std::max(1, int(std::ceil((b - a).norm() / spacing)));
    for (int k = 0; k < steps; ++k) sampled.push_back(a + (b - a) * (double(k) / steps));
  }
  return sampled;
}

// The die's top as a height over the plane: the plate's spline inside its outline; beyond it, the
// plane tangent to the plate at the nearest outline point (the plate carried on along its tangent,
// the extension), less the trench and plus the collar, profiles by the distance from the outline.
class DieTop {
 public:
  // The plate's height and slope (dh/du, dh/dv) at each outline point.
  DieTop(const ThinPlateSpline& spline, std::vector<Eigen::Vector2d> outline, std::vector<double> outlineHeights,
         std::vector<Eigen::Vector2d> outlineSlopes, const DieOptions& options)
      : spline_(spline), outline_(std::move(outline)), heights_(std::move(outlineHeights)), slopes_(std::move(outlineSlopes)), options_(options) {}

  double operator()(const Eigen::Vector2d& q) const {
    const double outside = signedDistanceToPolygon(outline_, q);
    if (outside <= 0.0) return spline_(q);
    static_assert(kJoinMm < kDieExtensionMm);
    const Tangent tangent = tangentAt(q);
    const double t = outside - options_.extensionMm;
    if (outside < kJoinMm) {
      // From the spline onto the tangent planes over the first millimetres, without a kink (the two
      // agree at the outline to hundredths of a millimetre, their slopes to a fraction of a degree).
      const double w = outside / kJoinMm, blend = w * w * (3.0 - 2.0 * w);
      return (1.0 - blend) * spline_(q) + blend * tangent.height;
    }
    if (t <= 0.0) return tangent.height;
    if (t < options_.trenchWidthMm && options_.trenchDepthMm > 0.0) {
      // The circle through the extension's heights at the trench's two rims on the way out through q.
      const Eigen::Vector2d inner = tangent.nearest + options_.extensionMm * tangent.outward;
      const Eigen::Vector2d outer = inner + options_.trenchWidthMm * tangent.outward;
      const double innerHeight = tangentAt(inner).height, slope = (tangentAt(outer).height - innerHeight) / options_.trenchWidthMm;
      return innerHeight + slope * t - trenchDepthAt(t, slope);
    }
    const double up = t - options_.trenchWidthMm;
    const double rise = up < options_.collarRampMm ? 0.5 * (1.0 - std::cos(M_PI * up / options_.collarRampMm)) : 1.0;
    return tangent.height + options_.collarHeightMm * rise;
  }

  // The planes tangent to the plate at the outline's points, at q, blended by their distance to q
  // over a width that grows with q's distance from the outline: near it, the nearest point's plane
  // (the plate carried on along its tangent); farther out, a smooth mean (the nearest plane alone
  // creases the top where the nearest point turns a corner of the outline). Its height at q, and
  // its slope on the way out from the nearest outline point to q.
  struct Tangent {
    double height = 0.0, outwardSlope = 0.0;
    Eigen::Vector2d nearest = Eigen::Vector2d::Zero(), outward = Eigen::Vector2d::UnitX();  // the outline's nearest point, the way out from it
  };
  Tangent tangentAt(const Eigen::Vector2d& q) const {
    double nearestSquared = std::numeric_limits<double>::infinity();
    Eigen::Vector2d nearest = outline_.front();
    for (std::size_t i = 0; i < outline_.size(); ++i) {
      const Eigen::Vector2d edge = outline_[(i + 1) % outline_.size()] - outline_[i];
      const double s = std::clamp(edge.squaredNorm() > 0.0 ? (q - outline_[i]).dot(edge) / edge.squaredNorm() : 0.0, 0.0, 1.0);
      const Eigen::Vector2d b = outline_[i] + s * edge;
      if ((q - b).squaredNorm() < nearestSquared) nearestSquared = (q - b).squaredNorm(), nearest = b;
    }
    const double width = std::max(kTangentBlendMinMm, kTangentBlendPerMm * std::sqrt(nearestSquared));
    double nearestVertexSquared = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector2d& b : outline_) nearestVertexSquared = std::min(nearestVertexSquared, (q - b).squaredNorm());
    double weightSum = 0.0, height = 0.0;
    Eigen::Vector2d slope = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < outline_.size(); ++i) {
      const double excess = (q - outline_[i]).squaredNorm() - nearestVertexSquared;
      if (excess > 25.0 * width * width) continue;
      const double weight = std::exp(-0.5 * excess / (width * width));
      weightSum += weight;
      height += weight * (heights_[i] + slopes_[i].dot(q - outline_[i]));
      slope += weight * slopes_[i];
    }
    Tangent tangent;
    tangent.height = height / weightSum;
    tangent.nearest = nearest;
    if (nearestSquared > 0.0) tangent.outward = (q - nearest).normalized();
    tangent.outwardSlope = nearestSquared > 0.0 ? (slope / weightSum).dot(tangent.outward) : 0.0;
    return tangent;
  }

  // The trench as a ball end mills it: in the upright plane across the outline, the circle through
  // its two rims on the extension (sloping by `slope`) and the point the depth below its middle; so
  // its floor's radius is the circle's on any slope (an upright profile sheared by the slope would
  // be tighter on one side). Depth under the extension at t across the trench.
  double trenchDepthAt(double t, double slope) const {
    if (options_.trenchDepthMm <= 0.0) return 0.0;
    const Circle circle = trenchCircle(slope);
    const double floor = circle.centreHeight - std::sqrt(std::max(circle.radius * circle.radius - std::pow(t - circle.centreAcross, 2), 0.0));
    return std::max(slope * t - floor, 0.0);
  }

  // Whether the trench's rims lie below its circle's centre on this slope (a ball from above reaches
  // its whole floor); else the higher rim would overhang.
  bool trenchReachableOn(double slope) const {
    if (options_.trenchDepthMm <= 0.0) return true;
    return std::max(0.0, slope * options_.trenchWidthMm) <= trenchCircle(slope).centreHeight + 1e-9;
  }

 private:
  struct Circle {
    double centreAcross = 0.0, centreHeight = 0.0, radius = 0.0;  // in (t, height above the trench's inner rim)
  };

  // Through (0, 0), (w, slope w) and (w/2, slope w/2 − d): on the chord's perpendicular bisector,
  // λ from it with |C − rim|² = |C − bottom|².
  Circle trenchCircle(double slope) const {
    const double w = options_.trenchWidthMm, d = options_.trenchDepthMm;
    const double stretch = std::sqrt(1.0 + slope * slope);
    const double halfChordSquared = 0.25 * w * w * stretch * stretch;
    const double lambda = (halfChordSquared - d * d) * stretch / (2.0 * d);
    return {0.5 * w - lambda * slope / stretch, 0.5 * w * slope + lambda / stretch, std::sqrt(halfChordSquared + lambda * lambda)};
  }

  const ThinPlateSpline& spline_;
  std::vector<Eigen::Vector2d> outline_;
  std::vector<double> heights_;
  std::vector<Eigen::Vector2d> slopes_;
  const DieOptions& options_;
};

// The top's largest concave curvature at q (1/mm; a hollow bends up toward the tool): the second
// fundamental form of the graph against the first, by central differences.
double hollowCurvature(const DieTop& top, const Eigen::Vector2d& q, double h) {
  // Each height once: the top walks the whole outline for every one.
  const Eigen::Vector2d x(h, 0.0), y(0.0, h);
  const double centre = top(q), east = top(q + x), west = top(q - x), north = top(q + y), south = top(q - y);
  const Eigen::Vector2d g((east - west) / (2 * h), (north - south) / (2 * h));
  Eigen::Matrix2d hessian;
  hessian(0, 0) = (east - 2 * centre + west) / (h * h);
  hessian(1, 1) = (north - 2 * centre + south) / (h * h);
  hessian(0, 1) = hessian(1, 0) = (top(q + x + y) - top(q + x - y) - top(q - x + y) + top(q - x - y)) / (4 * h * h);
  const Eigen::Matrix2d second = hessian / std::sqrt(1.0 + g.squaredNorm());
  const Eigen::Matrix2d first = Eigen::Matrix2d::Identity() + g * g.transpose();
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> principal(second, first);
  return principal.eigenvalues().maxCoeff();
}

}  // namespace

void checkDieOptions(const DieOptions& options) {
  requireInRange(options.extensionMm, 0.0, 60.0, "an extension");
  requireInRange(options.trenchWidthMm, 0.0, 30.0, "a trench width");
  requireInRange(options.trenchDepthMm, 0.0, 15.0, "a trench depth");
  if (options.trenchDepthMm > 0.5 * options.trenchWidthMm)
    throw Error(fmt::format("die: a trench {} mm deep must be at least {} mm wide (deeper than half its width is an undercut)",
                            options.trenchDepthMm, 2.0 * options.trenchDepthMm));
  requireInRange(options.collarHeightMm, 0.0, 40.0, "a collar height");
  requireInRange(options.collarRampMm, 1.0, 60.0, "a collar ramp");
  requireInRange(options.collarTopMm, 0.0, 60.0, "a collar top");
  requireInRange(options.baseMm, 2.0, 100.0, "a base");
  requireInRange(options.toolRadiusMm, 0.1, 20.0, "a tool radius");
  requireInRange(options.blankDiameterMm, 20.0, 500.0, "a blank diameter");
  requireInRange(options.gridMm, 0.2, 5.0, "a grid");
}

PlateSheet plateSheetOf(const TriMesh& plateSolid) {
  if (plateSolid.F.rows() < 8 || !isWatertight(plateSolid)) throw Error("die: the plate is not a closed solid");
  const Eigen::Vector3d bulge = bulgeDirection(plateSolid);
  const Eigen::MatrixX3d normals = faceNormals(plateSolid);
  Eigen::Index seed = 0;
  (normals * bulge).minCoeff(&seed);
  PlateSheet sheet;
  sheet.inside = keptFaces(plateSolid, smoothSheetFrom(plateSolid, normals, int(seed)));
  const Eigen::MatrixX3d insideNormals = faceNormals(sheet.inside);
  const Eigen::VectorXd areas = faceAreas(sheet.inside);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (Eigen::Index f = 0; f < insideNormals.rows(); ++f) sum -= areas(f) * insideNormals.row(f).transpose();
  if (areas.sum() < 0.3 * surfaceArea(plateSolid) || areas.sum() > 0.6 * surfaceArea(plateSolid) || sum.norm() < 1e-9)
    throw Error("die: the plate is not a thin sheet (its inside is not about half its surface)");
  sheet.axis = sum.normalized();
  for (Eigen::Index f = 0; f < insideNormals.rows(); ++f)
    if (-insideNormals.row(f).dot(sheet.axis) < 0.05)
      throw Error("die: the plate's inside is no height field along its mean normal (it folds over; it cannot be pressed on one die)");
  // A plate is thin: from its inside up the axis to its outside, at most kPlateMostThicknessMm.
  const SurfaceIndex solid(plateSolid);
  std::vector<double> thickness;
  for (Eigen::Index v = 0; v < sheet.inside.V.rows(); v += std::max<Eigen::Index>(1, sheet.inside.V.rows() / 400)) {
    const Eigen::Vector3d p = sheet.inside.V.row(v).transpose();
    if (const std::optional<SurfaceHit> hit = solid.firstHit(p + 1e-4 * sheet.axis, sheet.axis)) thickness.push_back(hit->distance + 1e-4);
  }
  if (thickness.empty()) throw Error("die: the plate has no outside over its inside");
  for (const double t : thickness) sheet.thicknessMean += t / double(thickness.size());
  for (const double t : thickness) sheet.thicknessSd += std::pow(t - sheet.thicknessMean, 2) / double(thickness.size());
  sheet.thicknessSd = std::sqrt(sheet.thicknessSd);
  if (sheet.thicknessMean > kPlateMostThicknessMm)
    throw Error(fmt::format("die: the mesh is no plate: it is {:.1f} mm thick on average (a plate is at most {} mm)", sheet.thicknessMean,
                            kPlateMostThicknessMm));
  // The outline: the longest border (the others are screw holes and perforations).
  const std::vector<std::vector<int>> loops = boundaryLoops(sheet.inside);
  if (loops.empty()) throw Error("die: the plate's inside has no border");
  const auto length = [&](const std::vector<int>& loop) {
    double sum = 0.0;
    for (std::size_t k = 0; k < loop.size(); ++k) sum += (sheet.inside.V.row(loop[(k + 1) % loop.size()]) - sheet.inside.V.row(loop[k])).norm();
    return sum;
  };
  sheet.outlineVertices = *std::max_element(loops.begin(), loops.end(), [&](const auto& a, const auto& b) { return length(a) < length(b); });
  for (const int v : sheet.outlineVertices) sheet.outline.push_back(sheet.inside.V.row(v).transpose());
  return sheet;
}

HydroformingDie makeDie(const TriMesh& plateSolid, const DieOptions& options) {
  checkDieOptions(options);
  const PlateSheet sheet = plateSheetOf(plateSolid);
  DieFrame frame{Eigen::Vector3d::Zero(), sheet.axis.unitOrthogonal(), Eigen::Vector3d::Zero(), sheet.axis};
  for (const Eigen::Vector3d& p : sheet.outline) frame.origin += p / double(sheet.outline.size());
  frame.v = frame.axis.cross(frame.u);

  // The plate's inside as a spline through its vertices (it is one, on a finer grid than needed).
  std::vector<Eigen::Vector2d> points;
  std::vector<double> heights;
  for (Eigen::Index v = 0; v < sheet.inside.V.rows(); ++v) {
    points.push_back(frame.flatten(sheet.inside.V.row(v).transpose()));
    heights.push_back(frame.height(sheet.inside.V.row(v).transpose()));
  }
  const ThinPlateSpline spline(points, heights, 0.0, kDieSplineCentres);
  // The height and slope at the outline from the sheet's own vertices there: a quadric through those
  // within kOutlineSlopeRadiusMm (a spline's slope drifts at the edge of its data, a plane's by the
  // curvature, single faces' normals by the border's irregular triangles).
  // The die's zones are measured from the outline's convex hull: beyond a concave stretch of the
  // plate's outline the way out from it would jump, and the trench and collar would crease there.
  // The hull is sampled every millimetre; inside it the spline (across a notch of the outline: the
  // plate's surface carried on smoothly).
  std::vector<Eigen::Vector2d> plateOutline;
  for (const Eigen::Vector3d& p : sheet.outline) plateOutline.push_back(frame.flatten(p));
  const std::vector<Eigen::Vector2d> outline = sampledConvexHull(plateOutline, kHullSampleMm);
  // The height and slope there from the sheet's own vertices where the hull runs along the plate's
  // edge: a quadric through those within kOutlineSlopeRadiusMm (a spline's slope drifts at the edge
  // of its data, single faces' normals with the border's irregular triangles); across a notch, the
  // spline's.
  std::vector<Eigen::Vector2d> outlineSlopes;
  std::vector<double> outlineHeights;
  for (const Eigen::Vector2d& b : outline) {
    if (signedDistanceToPolygon(plateOutline, b) > kHullOffEdgeMm) {
      outlineHeights.push_back(spline(b));
      outlineSlopes.push_back(spline.gradient(b));
      continue;
    }
    Eigen::Matrix<double, 6, 6> normalEquations = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> right = Eigen::Matrix<double, 6, 1>::Zero();
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector2d d = points[i] - b;
      if (d.norm() > kOutlineSlopeRadiusMm) continue;
      Eigen::Matrix<double, 6, 1> row;
      row << 1.0, d.x(), d.y(), d.x() * d.x(), d.x() * d.y(), d.y() * d.y();
      normalEquations += row * row.transpose();
      right += row * heights[i];
    }
    const Eigen::Matrix<double, 6, 1> quadric = normalEquations.ldlt().solve(right);
    outlineHeights.push_back(quadric(0));
    outlineSlopes.emplace_back(quadric(1), quadric(2));
  }
  const DieTop top(spline, outline, outlineHeights, outlineSlopes, options);

  // The trench must open upward all round: on the extension's steepest fall away from the outline,
  // or its steepest rise, the ball reaches its whole floor.
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const Eigen::Vector2d along = outline[(i + 1) % outline.size()] - outline[(i + outline.size() - 1) % outline.size()];
    Eigen::Vector2d out = Eigen::Vector2d(along.y(), -along.x()).normalized();
    if (signedDistanceToPolygon(outline, outline[i] + 0.1 * out) < 0.0) out = -out;
    const double slope = top.tangentAt(outline[i] + (options.extensionMm + 0.5 * options.trenchWidthMm) * out).outwardSlope;
    if (!top.trenchReachableOn(slope))
      throw Error(fmt::format("die: a trench {} mm wide and {} mm deep overhangs where the extension slopes {:.0f} degrees near "
                              "({:.1f}, {:.1f}, {:.1f}) mm: a shallower or wider trench",
                              options.trenchWidthMm, options.trenchDepthMm, std::atan(slope) * 180.0 / M_PI, sheet.outline[i].x(),
                              sheet.outline[i].y(), sheet.outline[i].z()));
  }

  HydroformingDie die;
  die.axis = frame.axis;
  die.plateThicknessMean = sheet.thicknessMean;
  die.plateThicknessSd = sheet.thicknessSd;
  const double reach = options.extensionMm + options.trenchWidthMm + options.collarRampMm + options.collarTopMm;
  const GridRegion region = triangulateGrownPolygon(outline, reach, options.gridMm);
  std::vector<double> topHeights;
  for (const Eigen::Vector2d& q : region.vertices) topHeights.push_back(top(q));

  // The blank: from the plate's middle to every point of the collar's outer edge along the top.
  double longestPath = 0.0;
  for (const int b : region.borders.front()) {
    const Eigen::Vector2d end = region.vertices[std::size_t(b)];
    const int steps = std::max(1, int(std::ceil(end.norm() / kBlankPathStepMm)));
    double path = 0.0;
    Eigen::Vector3d previous = frame.lift(Eigen::Vector2d::Zero(), top(Eigen::Vector2d::Zero()));
    for (int k = 1; k <= steps; ++k) {
      const Eigen::Vector2d q = end * (double(k) / steps);
      const Eigen::Vector3d p = frame.lift(q, top(q));
      path += (p - previous).norm();
      previous = p;
    }
    longestPath = std::max(longestPath, path);
  }
  die.neededBlankDiameterMm = 2.0 * longestPath;
  if (die.neededBlankDiameterMm > options.blankDiameterMm)
    throw Error(fmt::format("die: the blank must be at least {:.0f} mm across to cover the plate, its extension and the collar "
                            "(given {:.0f} mm): a larger blank, or a shorter extension",
                            std::ceil(die.neededBlankDiameterMm), options.blankDiameterMm));

  // The block: the top lifted, the bottom flat under it, walls along the axis between their borders.
  const double bottom = *std::min_element(topHeights.begin(), topHeights.end()) - options.baseMm;
  const Eigen::Index n = Eigen::Index(region.vertices.size());
  TriMesh topMesh;
  topMesh.V.resize(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) topMesh.V.row(i) = frame.lift(region.vertices[std::size_t(i)], topHeights[std::size_t(i)]).transpose();
  topMesh.F.resize(Eigen::Index(region.triangles.size()), 3);
  for (std::size_t t = 0; t < region.triangles.size(); ++t) topMesh.F.row(Eigen::Index(t)) = region.triangles[t].transpose();
  const std::vector<Edge> border = edgeTopology(topMesh).boundaryEdges;
  TriMesh& solid = die.solid;
  solid.V.resize(2 * n, 3);
  solid.V.topRows(n) = topMesh.V;
  for (Eigen::Index i = 0; i < n; ++i) solid.V.row(n + i) = frame.lift(region.vertices[std::size_t(i)], bottom).transpose();
  const Eigen::Index faces = topMesh.F.rows();
  solid.F.resize(2 * faces + 2 * Eigen::Index(border.size()), 3);
  solid.F.topRows(faces) = topMesh.F;
  for (Eigen::Index f = 0; f < faces; ++f) solid.F.row(faces + f) << int(n) + topMesh.F(f, 0), int(n) + topMesh.F(f, 2), int(n) + topMesh.F(f, 1);
  for (std::size_t e = 0; e < border.size(); ++e) {
    const int a = border[e][0], b = border[e][1];
    solid.F.row(2 * faces + 2 * Eigen::Index(e)) << b, a, a + int(n);
    solid.F.row(2 * faces + 2 * Eigen::Index(e) + 1) << b, a + int(n), b + int(n);
  }
  if (!isWatertight(solid)) throw Error("die: the block is not a closed solid");
  die.heightMm = *std::max_element(topHeights.begin(), topHeights.end()) - bottom;
  const std::vector<int>& rim = region.borders.front();
  for (std::size_t i = 0; i < rim.size(); ++i)
    for (std::size_t j = i + 1; j < rim.size(); ++j)
      die.footprintDiameterMm = std::max(die.footprintDiameterMm, (region.vertices[std::size_t(rim[i])] - region.vertices[std::size_t(rim[j])]).norm());

  // Milling along the axis: the top's steepest face, and its tightest hollow where the top is smooth
  // (the differences' stencil within the region, off the trench's rims: those are ridges, the top
  // turning down into the trench and back out of it, never hollows).
  const Eigen::MatrixX3d topNormals = faceNormals(topMesh);
  double flattest = 1.0;
  for (Eigen::Index f = 0; f < topNormals.rows(); ++f) flattest = std::min(flattest, topNormals.row(f).dot(frame.axis));
  die.steepestTopDegrees = std::acos(std::clamp(flattest, -1.0, 1.0)) * 180.0 / M_PI;
  const double step = 0.25 * options.gridMm;
  double tightest = 0.0;
  for (std::size_t i = 0; i < region.vertices.size(); ++i) {
    const Eigen::Vector2d& q = region.vertices[i];
    const double outside = signedDistanceToPolygon(outline, q);
    const double stencil = 2.0 * std::sqrt(2.0) * step;
    if (outside > reach - stencil) continue;
    if (options.trenchDepthMm > 0.0 && (std::abs(outside - options.extensionMm) < stencil ||
                                        std::abs(outside - options.extensionMm - options.trenchWidthMm) < stencil))
      continue;
    const double curvature = hollowCurvature(top, q, step);
    if (curvature > tightest) tightest = curvature, die.smallestHollowAt = topMesh.V.row(Eigen::Index(i)).transpose();
  }
  die.smallestHollowRadiusMm = tightest > 0.0 ? 1.0 / tightest : std::numeric_limits<double>::infinity();
  die.millable = die.steepestTopDegrees < 89.0 && die.smallestHollowRadiusMm >= options.toolRadiusMm * (1.0 - 1e-3);

  // How exactly the top carries the plate: its inside's vertices against the top.
  for (std::size_t i = 0; i < points.size(); ++i) die.plateToTopMaxMm = std::max(die.plateToTopMaxMm, std::abs(top(points[i]) - heights[i]));
  return die;
}

}  // namespace calvaria
