#include "calvaria/planning/plate/cranioplasty_plate.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/geometry/grown_polygon.hpp"
#include "calvaria/planning/geometry/thin_plate_spline.hpp"
#include "calvaria/planning/mesh/mesh_boolean.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "calvaria/planning/mesh/primitive_meshes.hpp"
#include "calvaria/planning/mesh/self_intersection.hpp"
#include "calvaria/planning/mesh/shell_thickening.hpp"
#include "calvaria/planning/mesh/short_edge_collapse.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"

namespace calvaria {
namespace {

constexpr double kFitMarginMm = 4.0;
constexpr double kPlateOutlierMm = 0.5;  // a height this far off the first spline, and four robust sigmas, is no outer table
constexpr double kPlateGrossOutlierMm = 5.0;  // and one this far off the region's quadric, and six sigmas
constexpr double kPlateMostLeftOut = 0.15;    // more of the heights than this off the surface: no plate
constexpr double kPlateGrooveMm = 0.1;         // bone this far under the fit is a groove the plate bridges
constexpr double kPlateGrooveWeight = 1e-3;   // and counts this much: next to nothing
constexpr double kPlateGrooveSpanMm = 4.0;     // against the bone's plane this far round it
constexpr int kPlateStiffenings = 12;         // times the smoothing is raised fourfold to meet the tightest bend
constexpr int kPlateUncrossings = 3;          // and again, at most, where the thickened solid crosses itself

// The plane across the region: (u, v) in it, heights along the axis.
struct PlateFrame {
  Eigen::Vector3d origin, u, v, axis;
  Eigen::Vector2d flatten(const Eigen::Vector3d& p) const { return {u.dot(p - origin), v.dot(p - origin)}; }
  Eigen::Vector3d lift(const Eigen::Vector2d& q, double h) const { return origin + q.x() * u + q.y() * v + h * axis; }
};

PlateFrame frameAlong(const Eigen::Vector3d& origin, const Eigen::Vector3d& axis) {
  PlateFrame frame{origin, axis.unitOrthogonal(), Eigen::Vector3d::Zero(), axis};
  frame.v = axis.cross(frame.u);
  return frame;
}

std::vector<Eigen::Vector3d> defectBorder(const TriMesh& defectSurface) {
  const std::vector<std::vector<int>> loops = boundaryLoops(defectSurface);
  if (loops.empty()) throw Error("plate: the surface across the defect has no border (it must be open, its border on the defect's rim)");
  const std::vector<int>& longest = *std::max_element(loops.begin(), loops.end(), [](const auto& a, const auto& b) { return a.size() < b.size(); });
  std::vector<Eigen::Vector3d> border;
  for (const int v : longest) border.push_back(defectSurface.V.row(v).transpose());
  return border;
}

Eigen::Vector3d meanNormal(const TriMesh& mesh) {
  const Eigen::MatrixX3d normals = faceNormals(mesh);
  const Eigen::VectorXd areas = faceAreas(mesh);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) sum += areas(f) * normals.row(f).transpose();
  if (sum.norm() < 1e-9) throw Error("plate: the surface across the defect has no mean direction");
  return sum.normalized();
}

// The outer table under a point of the region: the first surface met coming down the axis, the
// reconstruction inside the defect and the bone outside it.
struct RegionHeights {
  std::vector<Eigen::Vector2d> points;  // those with a height
  std::vector<double> heights;
  std::vector<Eigen::Vector3d> normals;
  std::vector<bool> onBone;
};

// The patient's side that faces the region's point q (the frame's origin the defect's centre) most
// squarely: the largest (d · ŝ)|s| of SideOverlap's blend.
PatientSide sideFacing(const PlateFrame& frame, const Eigen::Vector2d& q) {
  PatientSide best = PatientSide::Superior;
  double most = -1.0;
  for (const PatientSide side : kPatientSides) {
    const Eigen::Vector3d direction = patientDirection(side);
    const double along = q.normalized().dot(Eigen::Vector2d(frame.u.dot(direction), frame.v.dot(direction)));
    if (along > most) most = along, best = side;
  }
  return best;
}

// Inside the defect only the reconstruction counts (a ray through the hole meets bone deep below);
// outside it, whichever of the bone and the reconstruction comes first (the outermost surface, where
// the reconstruction's edge lies over the rim). A point inside the defect that the reconstruction
// does not cover is left out; one outside that meets nothing means the overlap leaves the bone.
RegionHeights heightsOver(const std::vector<Eigen::Vector2d>& points, const std::vector<Eigen::Vector2d>& defect, const PlateFrame& frame,
                          const SurfaceIndex& bone, const SurfaceIndex& reconstruction, double above) {
  RegionHeights region;
  for (const Eigen::Vector2d& q : points) {
    const Eigen::Vector3d start = frame.lift(q, above);
    const bool inDefect = signedDistanceToPolygon(defect, q) < 0.0;
    std::optional<SurfaceHit> hit = reconstruction.firstHit(start, -frame.axis);
    bool onBone = false;
    if (!inDefect) {
      const std::optional<SurfaceHit> boneHit = bone.firstHit(start, -frame.axis);
      if (boneHit && (!hit || boneHit->distance < hit->distance)) hit = boneHit, onBone = true;
      if (!hit) {
        const Eigen::Vector3d where = frame.lift(q, 0.0);
        const PatientSide side = sideFacing(frame, q);
        throw PlateOverlapOffBone(fmt::format("plate: the overlap runs off the bone toward {} near ({:.1f}, {:.1f}, {:.1f}) mm; give a smaller "
                                              "overlap there (--overlap-side {}=MM)",
                                              patientSideName(side), where.x(), where.y(), where.z(), patientSideName(side)),
                                  side, where);
      }
    }
    if (!hit) continue;
    region.points.push_back(q);
    region.heights.push_back(frame.axis.dot(hit->point - frame.origin));
    region.normals.push_back(hit->normal);
    region.onBone.push_back(onBone);
  }
  return region;
}

// The heights of the least-squares quadric h = a + b u + c v + d u² + e u v + f v² through the data,
// at its points: the region's shape without its detail, to find gross outliers against.
std::vector<double> quadricThrough(const RegionHeights& data) {
  const Eigen::Index n = Eigen::Index(data.points.size());
  Eigen::MatrixXd design(n, 6);
  Eigen::VectorXd heights(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector2d& q = data.points[std::size_t(i)];
    design.row(i) << 1.0, q.x(), q.y(), q.x() * q.x(), q.x() * q.y(), q.y() * q.y();
    heights(i) = data.heights[std::size_t(i)];
  }
  const Eigen::VectorXd fitted = design * design.colPivHouseholderQr().solve(heights);
  return std::vector<double>(fitted.data(), fitted.data() + n);
}

// The data without the heights farther from `predicted` than both floorMm and `sigmas` robust
// standard deviations (1.4826 times the median absolute residual).
RegionHeights leftOutFarFrom(const RegionHeights& data, const std::vector<double>& predicted, double floorMm, double sigmas) {
  std::vector<double> residuals;
  for (std::size_t i = 0; i < data.points.size(); ++i) residuals.push_back(std::abs(predicted[i] - data.heights[i]));
  std::vector<double> sorted = residuals;
  std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
  const double limit = std::max(floorMm, sigmas * 1.4826 * sorted[sorted.size() / 2]);
  RegionHeights kept;
  for (std::size_t i = 0; i < residuals.size(); ++i) {
    if (residuals[i] > limit) continue;
    kept.points.push_back(data.points[i]);
    kept.heights.push_back(data.heights[i]);
    kept.normals.push_back(data.normals[i]);
    kept.onBone.push_back(data.onBone[i]);
  }
  return kept;
}

// The largest principal curvature (1/mm) of the graph z = f(u, v) at the points: the eigenvalues of
// the second fundamental form (the Hessian over √(1 + |∇f|²)) against the first (I + ∇f ∇fᵀ).
double largestCurvature(const ThinPlateSpline& spline, const std::vector<Eigen::Vector2d>& points) {
  double largest = 0.0;
  for (const Eigen::Vector2d& q : points) {
    const double h = 0.25;
    const Eigen::Vector2d g = spline.gradient(q);
    Eigen::Matrix2d hessian;
    hessian.col(0) = (spline.gradient(q + Eigen::Vector2d(h, 0)) - spline.gradient(q - Eigen::Vector2d(h, 0))) / (2 * h);
    hessian.col(1) = (spline.gradient(q + Eigen::Vector2d(0, h)) - spline.gradient(q - Eigen::Vector2d(0, h))) / (2 * h);
    const Eigen::Matrix2d second = 0.5 * (hessian + hessian.transpose()) / std::sqrt(1.0 + g.squaredNorm());
    const Eigen::Matrix2d first = Eigen::Matrix2d::Identity() + g * g.transpose();
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> principal(second, first);
    largest = std::max(largest, principal.eigenvalues().cwiseAbs().maxCoeff());
  }
  return largest;
}

// The least-squares plane h = a + b Δu + c Δv through the bone's heights within `radius` of data
// point `at` (none with fewer than 4 or on a line): the bone's own tangent there, its detail aside.
std::optional<Eigen::Vector3d> bonePlaneAround(const RegionHeights& data, std::size_t at, double radius) {
  Eigen::Matrix3d normalEquations = Eigen::Matrix3d::Zero();
  Eigen::Vector3d right = Eigen::Vector3d::Zero();
  int near = 0;
  const Eigen::Vector2d& q = data.points[at];
  for (std::size_t j = 0; j < data.points.size(); ++j) {
    if (!data.onBone[j] || (data.points[j] - q).norm() > radius) continue;
    const Eigen::Vector3d row(1.0, data.points[j].x() - q.x(), data.points[j].y() - q.y());
    normalEquations += row * row.transpose();
    right += row * data.heights[j];
    ++near;
  }
  if (near < 4 || std::abs(normalEquations.determinant()) < 1e-9) return std::nullopt;
  return normalEquations.ldlt().solve(right);
}

// Per data point: bone lying more than kPlateGrooveMm under the plane through the bone within
// kPlateGrooveSpanMm of it.
std::vector<bool> inGrooves(const RegionHeights& data) {
  std::vector<bool> groove(data.points.size(), false);
  for (std::size_t i = 0; i < data.points.size(); ++i)
    if (data.onBone[i])
      if (const std::optional<Eigen::Vector3d> plane = bonePlaneAround(data, i, kPlateGrooveSpanMm))
        groove[i] = data.heights[i] < (*plane)(0) - kPlateGrooveMm;
  return groove;
}

Eigen::Vector3d splineNormal(const ThinPlateSpline& spline, const PlateFrame& frame, const Eigen::Vector2d& q) {
  const Eigen::Vector2d g = spline.gradient(q);
  return (frame.axis - g.x() * frame.u - g.y() * frame.v).normalized();
}

// The overlap at a point of the region, seen from the defect's centre (SideOverlap's blend).
class OverlapRound {
 public:
  OverlapRound(const PlateOptions& options, const PlateFrame& frame, const Eigen::Vector2d& centre) : centre_(centre), overlap_(options.overlapMm) {
    for (const PatientSide side : kPatientSides) {
      const Eigen::Vector3d direction = patientDirection(side);
      const Eigen::Vector2d onPlane(frame.u.dot(direction), frame.v.dot(direction));
      double mm = options.overlapMm;
      for (const SideOverlap& given : options.sideOverlaps)
        if (given.side == side) mm = given.mm;
      if (onPlane.norm() > 1e-6) sides_.push_back({onPlane, mm});
    }
  }
  double operator()(const Eigen::Vector2d& q) const {
    const Eigen::Vector2d d = q - centre_;
    if (d.norm() < 1e-9) return overlap_;
    double weights = 0.0, sum = 0.0;
    for (const auto& [onPlane, mm] : sides_) {
      const double along = std::max(0.0, d.normalized().dot(onPlane));  // (d · ŝ) |s|
      weights += along * along;
      sum += along * along * mm;
    }
    return weights > 0.0 ? sum / weights : overlap_;
  }

 private:
  Eigen::Vector2d centre_;
  double overlap_;
  std::vector<std::pair<Eigen::Vector2d, double>> sides_;
};

// How far the region reaches beyond the defect at each of the plane's points q (the distance the
// defect's outline is grown by there), and at most: the options' overlaps blended round the defect,
// or as far as the given outline.
struct RegionReach {
  std::function<double(const Eigen::Vector2d&)> at;
  double largest = 0.0;
};

bool segmentsCross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  const auto side = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
    return (q - p).x() * (r - p).y() - (q - p).y() * (r - p).x();
  };
  return side(a, b, c) * side(a, b, d) < 0.0 && side(c, d, a) * side(c, d, b) < 0.0;
}

RegionReach regionReach(const PlateOptions& options, const PlateFrame& frame, const std::vector<Eigen::Vector2d>& defect) {
  if (options.outline.empty()) {
    const auto round = std::make_shared<OverlapRound>(options, frame, Eigen::Vector2d::Zero());  // the frame's origin is the defect's centre
    return {[round](const Eigen::Vector2d& q) { return (*round)(q); }, largestOverlap(options)};
  }
  std::vector<Eigen::Vector2d> outline;
  for (const Eigen::Vector3d& p : options.outline) outline.push_back(frame.flatten(p));
  for (std::size_t i = 0; i < outline.size(); ++i)
    for (std::size_t j = i + 2; j < outline.size(); ++j)
      if ((i > 0 || j + 1 < outline.size()) && segmentsCross(outline[i], outline[i + 1], outline[j], outline[(j + 1) % outline.size()]))
        throw Error(fmt::format("plate: the outline crosses itself between its points {} and {}", i + 1, j + 1));
  for (const Eigen::Vector2d& q : defect)
    if (signedDistanceToPolygon(outline, q) > -0.5) {
      const Eigen::Vector3d where = frame.lift(q, 0.0);
      throw Error(fmt::format("plate: the outline does not enclose the defect near ({:.1f}, {:.1f}, {:.1f}) mm (it must run on the bone round it)",
                              where.x(), where.y(), where.z()));
    }
  double largest = 0.0;
  for (const Eigen::Vector2d& q : outline) largest = std::max(largest, signedDistanceToPolygon(defect, q));
  // Grown by this, the defect's outline becomes the given one: its value, the distance beyond the
  // grown border, is the distance beyond the outline.
  return {[defect, outline](const Eigen::Vector2d& q) { return signedDistanceToPolygon(defect, q) - signedDistanceToPolygon(outline, q); },
          largest + 1.0};
}

// The solid less a cylinder through each hole (32 sides, reaching past both faces), without the
// slivers where the cut's corners fall a hair from the grid's (they would not survive STL's floats).
TriMesh drilled(const TriMesh& solid, const std::vector<PlateHole>& holes, double thickness) {
  TriMesh cylinders;
  for (const PlateHole& hole : holes)
    appendMesh(cylinders, cylinderMesh(hole.centre + 0.5 * thickness * hole.axis, hole.axis, 0.5 * hole.diameterMm, thickness + 1.0, 32));
  return withoutShortEdges(meshDifference(solid, cylinders));
}

}  // namespace

double smallestOverlap(const PlateOptions& options) {
  double smallest = options.overlapMm;
  for (const SideOverlap& side : options.sideOverlaps) smallest = std::min(smallest, side.mm);
  return smallest;
}

double largestOverlap(const PlateOptions& options) {
  double largest = options.overlapMm;
  for (const SideOverlap& side : options.sideOverlaps) largest = std::max(largest, side.mm);
  return largest;
}

void checkPlateOptions(const PlateOptions& options) {
  if (!std::isfinite(options.overlapMm) || options.overlapMm <= 0.0) throw Error("plate: the overlap must be more than 0 mm");
  for (std::size_t i = 0; i < options.sideOverlaps.size(); ++i) {
    const SideOverlap& side = options.sideOverlaps[i];
    if (!std::isfinite(side.mm) || side.mm <= 0.0)
      throw Error(fmt::format("plate: the overlap toward {} must be more than 0 mm", patientSideName(side.side)));
    for (std::size_t j = 0; j < i; ++j)
      if (options.sideOverlaps[j].side == side.side) throw Error(fmt::format("plate: the overlap toward {} is given twice", patientSideName(side.side)));
  }
  if (!std::isfinite(options.thicknessMm) || options.thicknessMm < 0.1 || options.thicknessMm > 3.0)
    throw Error(fmt::format("plate: a thickness of {} mm is outside 0.1-3 mm", options.thicknessMm));
  if (!std::isfinite(options.gridMm) || options.gridMm < 0.1 || options.gridMm > 5.0) throw Error("plate: the grid must be 0.1-5 mm");
  if (options.smoothing && (!std::isfinite(*options.smoothing) || *options.smoothing < 0.0))
    throw Error("plate: the smoothing must be 0 or more (or chosen by cross-validation)");
  if (options.fitPoints < 20) throw Error("plate: at least 20 fit points are needed");
  if (options.screwSpacingMm && (!std::isfinite(*options.screwSpacingMm) || *options.screwSpacingMm < 5.0))
    throw Error("plate: screw holes must be at least 5 mm apart");
  if (!std::isfinite(options.screwDiameterMm) || options.screwDiameterMm < 0.5 || options.screwDiameterMm > 0.8 * smallestOverlap(options))
    throw Error(fmt::format("plate: a screw hole of {} mm is outside 0.5 mm to 0.8 of the overlap", options.screwDiameterMm));
  for (const Eigen::Vector3d& p : options.screwPositions)
    if (!p.allFinite()) throw Error("plate: a screw position is not finite");
  if (options.screwSpacingMm && !options.screwPositions.empty())
    throw Error("plate: screw holes picked one by one and a screw spacing cannot be given together");
  if (options.screwSpacingMm && options.screwDiameterMm > 0.5 * *options.screwSpacingMm)
    throw Error("plate: a screw hole must be at most half its spacing across");
  if (options.perforationSpacingMm && (!std::isfinite(*options.perforationSpacingMm) || *options.perforationSpacingMm < 3.0))
    throw Error("plate: perforations must be at least 3 mm apart");
  if (!std::isfinite(options.perforationDiameterMm) || options.perforationDiameterMm < 0.3 ||
      (options.perforationSpacingMm && options.perforationDiameterMm > 0.5 * *options.perforationSpacingMm))
    throw Error("plate: a perforation must be 0.3 mm or more across and at most half its spacing");
  if (!options.outline.empty()) {
    if (options.outline.size() < 3) throw Error("plate: an outline needs at least 3 points");
    for (const Eigen::Vector3d& p : options.outline)
      if (!p.allFinite()) throw Error("plate: an outline point is not finite");
    if (!options.sideOverlaps.empty()) throw Error("plate: an outline and overlaps by side cannot be given together (the outline sets the overlap)");
  }
  if (!std::isfinite(options.boneWeight) || options.boneWeight < 1.0) throw Error("plate: the bone's weight must be 1 or more");
}

CranioplastyPlate makePlate(const TriMesh& skull, const TriMesh& defectSurface, const PlateOptions& options) {
  checkPlateOptions(options);
  CranioplastyPlate plate;
  plate.defectOutline = defectBorder(defectSurface);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : plate.defectOutline) centre += p / double(plate.defectOutline.size());
  const SurfaceIndex bone(skull), reconstruction(defectSurface);
  for (std::size_t i = 0; i < options.outline.size(); ++i)
    if (!bone.closestPoint(options.outline[i], kPlateOutlineOnBoneMm)) {
      const Eigen::Vector3d& p = options.outline[i];
      throw Error(fmt::format("plate: outline point {} ({:.1f}, {:.1f}, {:.1f}) is off the bone (more than {} mm from it)", i + 1, p.x(), p.y(), p.z(),
                              kPlateOutlineOnBoneMm));
    }
  const BoundingBox box = boundingBox(skull);
  const double above = (box.max - box.min).norm() + 10.0;  // a start above everything along any axis

  // The axis: the reconstruction's mean normal first, then the whole region's (bone and defect).
  PlateFrame frame = frameAlong(centre, meanNormal(defectSurface));
  std::vector<Eigen::Vector2d> defect;
  GridRegion fitRegion;
  RegionHeights fitHeights;
  RegionReach reach;  // in the frame of the last pass, the plate's
  for (int pass = 0; pass < 2; ++pass) {
    defect.clear();
    for (const Eigen::Vector3d& p : plate.defectOutline) defect.push_back(frame.flatten(p));
    // The fit points: a grid over the region grown kFitMarginMm more (a spline bends at the edge of
    // its data: the plate's edge stays inside it), at the spacing that gives about fitPoints of them;
    // without the margin where it would run off the bone.
    reach = regionReach(options, frame, defect);
    for (const double margin : {kFitMarginMm, 0.0}) {
      const auto grown = [&](const Eigen::Vector2d& q) { return reach.at(q) + margin; };
      const GridRegion rough = triangulateGrownPolygon(defect, grown, reach.largest + margin, 4.0);
      double area = 0.0;
      for (const Eigen::Vector3i& t : rough.triangles) {
        const Eigen::Vector2d a = rough.vertices[std::size_t(t[0])], b = rough.vertices[std::size_t(t[1])], c = rough.vertices[std::size_t(t[2])];
        area += 0.5 * std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
      }
      fitRegion = triangulateGrownPolygon(defect, grown, reach.largest + margin, std::max(std::sqrt(area / double(options.fitPoints)), 0.5));
      try {
        // The grid's nodes only: the crossings on its edges can lie a hair from a node, and two
        // heights that close (the bone's and the reconstruction's at the rim) would make an
        // interpolating spline leap between them.
        std::vector<Eigen::Vector2d> nodes;
        for (std::size_t v = 0; v < fitRegion.vertices.size(); ++v)
          if (fitRegion.gridNode[v]) nodes.push_back(fitRegion.vertices[v]);
        fitHeights = heightsOver(nodes, defect, frame, bone, reconstruction, above);
        break;
      } catch (const Error&) {
        if (margin == 0.0) throw;
      }
    }
    if (pass == 1) break;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& n : fitHeights.normals) sum += n;
    frame = frameAlong(centre, sum.normalized());
  }
  plate.axis = frame.axis;

  // The smoothing as given or by cross-validation over all heights alike (the data's own roughness);
  // the fit then weighs the bone above the reconstruction.
  const auto smoothingFor = [&](const RegionHeights& data) {
    return options.smoothing ? *options.smoothing
                             : ThinPlateSpline::fittedByCrossValidation(data.points, data.heights, 2 * options.fitPoints).smoothing();
  };
  // A plate rests on the bone's crests: bone more than kPlateGrooveMm under the plane through the
  // bone around it (a vessel groove, a suture, which the bone's weight would press the plate into)
  // counts next to nothing.
  const auto fitAt = [&](const RegionHeights& data, double smoothing) {
    std::vector<double> weights;
    const std::vector<bool> groove = inGrooves(data);
    for (std::size_t i = 0; i < data.points.size(); ++i)
      weights.push_back(!data.onBone[i] ? 1.0 : groove[i] ? kPlateGrooveWeight : options.boneWeight);
    return ThinPlateSpline(data.points, data.heights, smoothing, 2 * options.fitPoints, weights);
  };
  const auto fit = [&](const RegionHeights& data) { return fitAt(data, smoothingFor(data)); };
  // Heights that are not the outer table (a ray past the rim that met the defect's wall or the
  // inside of the skull, a fragment) stand far off the surface: the gross ones (centimetres) off a
  // quadric through all heights, then those off a first spline; the spline fitted again without them.
  const std::size_t heightsFound = fitHeights.points.size();
  fitHeights = leftOutFarFrom(fitHeights, quadricThrough(fitHeights), kPlateGrossOutlierMm, 6.0);
  ThinPlateSpline spline = fit(fitHeights);
  std::vector<double> fitted;
  for (const Eigen::Vector2d& q : fitHeights.points) fitted.push_back(spline(q));
  RegionHeights kept = leftOutFarFrom(fitHeights, fitted, kPlateOutlierMm, 4.0);
  if (kept.points.size() < fitHeights.points.size()) {
    fitHeights = std::move(kept);
    spline = fit(fitHeights);
  }
  plate.heightsLeftOut = int(heightsFound - fitHeights.points.size());
  if (double(plate.heightsLeftOut) > kPlateMostLeftOut * double(heightsFound))
    throw Error(fmt::format("plate: {} of the region's {} heights are off its surface (the overlap crosses the defect's wall or "
                            "leaves the bone; a smaller overlap)",
                            plate.heightsLeftOut, heightsFound));

  // The plate bends no tighter than kPlateTightestBendMm (a vessel groove or a step in the mesh
  // would otherwise be pressed into it, and the die could not be milled): more smoothing until so.
  const GridRegion region = triangulateGrownPolygon(defect, reach.at, reach.largest, options.gridMm);
  // The overlap as made: how far the outline lies beyond the defect, round it.
  plate.overlapMinMm = std::numeric_limits<double>::infinity();
  for (const int v : region.borders.front()) {
    const double beyond = signedDistanceToPolygon(defect, region.vertices[std::size_t(v)]);
    plate.overlapMinMm = std::min(plate.overlapMinMm, beyond), plate.overlapMaxMm = std::max(plate.overlapMaxMm, beyond);
  }
  if ((options.screwSpacingMm || !options.screwPositions.empty()) && options.screwDiameterMm > 0.8 * plate.overlapMinMm)
    throw Error(fmt::format("plate: a screw hole of {} mm does not fit the overlap where it is {:.1f} mm wide", options.screwDiameterMm,
                            plate.overlapMinMm));
  for (int stiffening = 0; largestCurvature(spline, region.vertices) > 1.0 / kPlateTightestBendMm; ++stiffening) {
    if (stiffening == kPlateStiffenings)
      throw Error(fmt::format("plate: the region bends tighter than {} mm radius at any smoothing up to {:.3g} mm² (a smaller overlap)",
                              kPlateTightestBendMm, spline.smoothing()));
    spline = fitAt(fitHeights, std::max(4.0 * spline.smoothing(), 0.01));
  }
  // A height field: the spline no steeper than kPlateSteepestDegrees to the axis anywhere (a mesher's
  // staircase makes single faces steep; the spline's slope is the surface's).
  const double steepest = std::tan(kPlateSteepestDegrees * M_PI / 180.0);
  for (std::size_t i = 0; i < region.vertices.size(); ++i)
    if (spline.gradient(region.vertices[i]).norm() > steepest) {
      const Eigen::Vector3d p = frame.lift(region.vertices[i], spline(region.vertices[i]));
      throw Error(fmt::format("plate: the region is no height field along its mean normal: the surface at ({:.1f}, {:.1f}, {:.1f}) mm "
                              "is steeper than {:.0f} degrees to it (a smaller overlap)",
                              p.x(), p.y(), p.z(), kPlateSteepestDegrees));
    }
  // The inside: the region's grid lifted onto the spline, its faces turned toward the bone; thickened
  // away from the bone into the solid. Where the solid crosses itself (a tight spot of the border on a
  // stair-stepped mesh: a few faces) the spline is stiffened as for the bend, up to kPlateUncrossings times.
  TriMesh& inside = plate.inside;
  for (int uncrossing = 0;; ++uncrossing) {
    inside.V.resize(Eigen::Index(region.vertices.size()), 3);
    for (std::size_t i = 0; i < region.vertices.size(); ++i)
      inside.V.row(Eigen::Index(i)) = frame.lift(region.vertices[i], spline(region.vertices[i])).transpose();
    inside.F.resize(Eigen::Index(region.triangles.size()), 3);
    for (std::size_t t = 0; t < region.triangles.size(); ++t)
      inside.F.row(Eigen::Index(t)) << region.triangles[t][0], region.triangles[t][2], region.triangles[t][1];
    // Away from the bone by the thickness: the sheet's outward side faces the bone, so thickening it
    // "inward" moves the copy out of the head, and the solid is oriented as it should be.
    plate.solid = thickenInward(inside, options.thicknessMm);
    if (!isWatertight(plate.solid)) throw Error("plate: the thickened plate is not a closed solid");
    if (selfIntersectingFacePairs(plate.solid) == 0) break;
    if (uncrossing == kPlateUncrossings) throw Error("plate: the plate intersects itself (a smaller overlap, or more smoothing)");
    spline = fitAt(fitHeights, std::max(4.0 * spline.smoothing(), 0.01));
  }
  plate.smoothing = spline.smoothing();
  double squared = 0.0;
  for (std::size_t i = 0; i < fitHeights.points.size(); ++i) squared += std::pow(spline(fitHeights.points[i]) - fitHeights.heights[i], 2);
  plate.fitRms = std::sqrt(squared / double(fitHeights.points.size()));
  for (const int v : region.borders.front()) plate.outline.push_back(inside.V.row(v).transpose());
  plate.area = surfaceArea(inside);
  plate.volume = signedVolume(plate.solid);
  // The thickness: from the outside's vertices (those off the inside) to the inside.
  {
    const SurfaceIndex sheet(inside);
    std::vector<double> thickness;
    for (Eigen::Index v = 0; v < plate.solid.V.rows(); ++v)
      if (const std::optional<SurfacePoint> nearest = sheet.closestPoint(plate.solid.V.row(v).transpose(), 2.0 * options.thicknessMm))
        if (nearest->distance > 0.5 * options.thicknessMm) thickness.push_back(nearest->distance);
    for (const double t : thickness) plate.thicknessMean += t / double(thickness.size());
    for (const double t : thickness) plate.thicknessSd += std::pow(t - plate.thicknessMean, 2) / double(thickness.size());
    plate.thicknessSd = std::sqrt(plate.thicknessSd);
  }

  // How it sits: the inside to the bone in the overlap (1 mm clear of the defect's rim, where the bone
  // turns into the hole), its curvature, and its slope against the bone just outside the defect.
  double gapSum = 0.0;
  int gapCount = 0;
  for (std::size_t i = 0; i < region.vertices.size(); ++i) {
    const Eigen::Vector2d& q = region.vertices[i];
    const double outside = signedDistanceToPolygon(defect, q);
    const Eigen::Vector3d p = inside.V.row(Eigen::Index(i)).transpose();
    if (outside > 1.0) {
      if (const std::optional<SurfacePoint> nearest = bone.closestPoint(p, 20.0)) {
        gapSum += nearest->distance;
        plate.overlapGapMax = std::max(plate.overlapGapMax, nearest->distance);
        ++gapCount;
      }
    }
  }
  plate.maxCurvature = largestCurvature(spline, region.vertices);
  plate.overlapGapMean = gapCount > 0 ? gapSum / gapCount : 0.0;
  // The bone's slope next to the defect: the least-squares plane through the bone's heights within
  // 5 mm (a mesher's staircase tilts single faces; the plane is the bone's own tangent).
  for (std::size_t i = 0; i < fitHeights.points.size(); ++i) {
    const Eigen::Vector2d& q = fitHeights.points[i];
    const double outside = signedDistanceToPolygon(defect, q);
    if (!fitHeights.onBone[i] || outside > 3.0) continue;
    const std::optional<Eigen::Vector3d> planeFit = bonePlaneAround(fitHeights, i, 5.0);
    if (!planeFit) continue;
    const Eigen::Vector3d boneNormal = (frame.axis - (*planeFit)(1) * frame.u - (*planeFit)(2) * frame.v).normalized();
    const double cosine = std::clamp(splineNormal(spline, frame, q).dot(boneNormal), -1.0, 1.0);
    plate.borderSlopeChangeDegrees = std::max(plate.borderSlopeChangeDegrees, std::acos(cosine) * 180.0 / M_PI);
  }
  // Holes, cut through the solid along the plate's normal: screws along the middle of the overlap,
  // perforations on a grid over the defect (clear of its border by their own spacing's half).
  const auto holeAt = [&](const Eigen::Vector2d& q, double diameter) {
    return PlateHole{frame.lift(q, spline(q)), splineNormal(spline, frame, q), diameter};
  };
  if (options.screwSpacingMm) {
    const GridRegion middle =
        triangulateGrownPolygon(defect, [&](const Eigen::Vector2d& q) { return 0.5 * reach.at(q); }, 0.5 * reach.largest, options.gridMm);
    const std::vector<int>& loop = middle.borders.front();
    double along = 0.0, next = 0.0;
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const Eigen::Vector2d a = middle.vertices[std::size_t(loop[k])], b = middle.vertices[std::size_t(loop[(k + 1) % loop.size()])];
      const double length = (b - a).norm();
      for (; next < along + length; next += *options.screwSpacingMm) plate.screwHoles.push_back(holeAt(a + (b - a) * ((next - along) / length), options.screwDiameterMm));
      along += length;
    }
    // The last one too near the first along the loop: dropped.
    if (plate.screwHoles.size() > 1 && along - (next - *options.screwSpacingMm) < 0.5 * *options.screwSpacingMm) plate.screwHoles.pop_back();
  }
  // Picked ones: on the overlap, clear of the defect's border, the plate's and each other.
  const double clear = 0.5 * options.screwDiameterMm + kPlateScrewClearanceMm;
  for (std::size_t k = 0; k < options.screwPositions.size(); ++k) {
    const Eigen::Vector3d& p = options.screwPositions[k];
    const Eigen::Vector2d q = frame.flatten(p);
    const double beyond = signedDistanceToPolygon(defect, q);
    if (beyond < clear || beyond > reach.at(q) - clear)
      throw Error(fmt::format("plate: screw hole {} at ({:.1f}, {:.1f}, {:.1f}) mm is not on the overlap (it must lie on the bone between the "
                              "defect's border and the plate's, {:.1f} mm clear of both)",
                              k + 1, p.x(), p.y(), p.z(), clear));
    for (std::size_t j = 0; j < k; ++j)
      if ((frame.flatten(options.screwPositions[j]) - q).norm() < 2.0 * clear)
        throw Error(fmt::format("plate: screw holes {} and {} are closer than {:.1f} mm", j + 1, k + 1, 2.0 * clear));
    plate.screwHoles.push_back(holeAt(q, options.screwDiameterMm));
  }
  if (options.perforationSpacingMm) {
    const double step = *options.perforationSpacingMm;
    Eigen::Vector2d low = defect.front(), high = defect.front();
    for (const Eigen::Vector2d& q : defect) low = low.cwiseMin(q), high = high.cwiseMax(q);
    for (double x = std::floor(low.x() / step) * step; x <= high.x(); x += step)
      for (double y = std::floor(low.y() / step) * step; y <= high.y(); y += step)
        if (signedDistanceToPolygon(defect, Eigen::Vector2d(x, y)) < -0.5 * step)
          plate.perforations.push_back(holeAt(Eigen::Vector2d(x, y), options.perforationDiameterMm));
  }
  if (!plate.screwHoles.empty() || !plate.perforations.empty()) {
    std::vector<PlateHole> holes = plate.screwHoles;
    holes.insert(holes.end(), plate.perforations.begin(), plate.perforations.end());
    plate.solid = drilled(plate.solid, holes, options.thicknessMm);
    if (!isWatertight(plate.solid)) throw Error("plate: the drilled plate is not a closed solid");
    plate.volume = signedVolume(plate.solid);
  }
  return plate;
}

}  // namespace calvaria
