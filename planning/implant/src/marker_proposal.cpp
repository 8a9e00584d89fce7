// Automatic marker placement: a defect needs no clicks.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>

#include "bone_tables.hpp"
#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/implant/marker_proposal.hpp"
#include "calvaria/planning/common/percentile.hpp"

namespace calvaria {
namespace {

constexpr double kRayStart = 60.0;   // mm above the patch centre where the marker rays start
constexpr double kRadialStep = 1.0;  // mm between probes when walking out to the border
constexpr int kBisections = 7;       // refine the border to kRadialStep / 2^7 < 0.01 mm
constexpr double kRimStep = 0.5;     // mm between probes walking the defect's wall out to the rim
constexpr double kSolidRun = 2.0;    // mm of bone that must follow the border (ignores loose specks in the hole)
constexpr double kSlopeReach = 3.0;  // mm either side of a point over which the reference's tilt is taken
constexpr double kWallReach = 15.0;  // mm beyond where bone begins that the rim is looked for (a 45° bevel through 10 mm of bone)
// mm the table's height over the reference may change within kOnTable: more than a voxel's stair step
// of a segmentation meshed without smoothing (0.9 mm on the bundled CT), less than a 45° bevel drops
constexpr double kRimDrop = 1.0;
constexpr double kOnTable = 2.0;     // mm the bone must follow the table beyond the rim
constexpr std::size_t kRimNeighbours = 3;    // border points either side a rim is compared with
constexpr double kRimOutlier = 4.0;  // mm wider than theirs that a wall is not believed
constexpr double kRimInset = 0.5;    // mm inside the rim where the wall under the border is probed
constexpr double kWallAbove = 0.5;   // mm above the outside surface that bone still counts as the wall
constexpr double kInnerRimBack = 1.0;  // mm inside where bone begins from above that the inner rim is looked for
constexpr double kWallRow = 1.5;     // mm inside the border: a row of markers along the wall
constexpr double kMinimumMarkerGap = 0.4;  // mm between two markers of one surface
constexpr double kSmallestHoleRadius = 2.0;  // mm: a border closer to the centre all round is no hole (a burr hole is 7 mm across)

using Polygon = std::vector<Eigen::Vector2d>;

// Rays parallel to the axis, from above the patch, through a point of the parameter plane.
class RayProbe {
 public:
  RayProbe(const SurfaceIndex& skull, const SurfaceIndex& referenceSurface, const DefectPatch& patch,
           const MarkerProposalOptions& options, const SurfaceIndex* borderGuide)
      : skull_(skull), reference_(referenceSurface), guide_(borderGuide ? *borderGuide : referenceSurface), patch_(patch), options_(options),
        guideTolerance_(borderGuide ? options.borderGuideTolerance : options.tableTolerance) {}

  // The reference's tables under q: nullopt where the reference has no surface near the patch there
  // (a hole in the reference must not let the far side of the head stand in). The first face entered
  // is its outer surface, however it is tilted.
  std::optional<detail::BoneTables> referenceAt(const Eigen::Vector2d& q) const { return surfaceAt(reference_, q); }

  // The skull's tables under q, looking only near the reference's outer surface.
  detail::BoneTables skullAt(const Eigen::Vector2d& q, double referenceDistance) const {
    return skullNear(q, referenceDistance, options_.tableTolerance);
  }

  // The skull's outer table under q, in the bone that begins near the guide.
  std::optional<SurfaceHit> outerTable(const Eigen::Vector2d& q) const {
    const auto tables = skullNearGuide(q);
    return tables ? tables->outer : std::nullopt;
  }

  std::optional<SurfaceHit> referenceTable(const Eigen::Vector2d& q, MarkerSide side) const {
    const auto tables = referenceAt(q);
    if (!tables) return std::nullopt;
    return side == MarkerSide::Outside ? tables->outer : tables->inner;
  }

  Eigen::Vector3d origin(const Eigen::Vector2d& q) const { return patch_.lift(q, kRayStart); }

  // The height of the first bone entered under q near the guide, table or wall.
  std::optional<double> entryHeight(const Eigen::Vector2d& q) const {
    const auto tables = skullNearGuide(q);
    if (!tables || !tables->entry) return std::nullopt;
    return patch_.height(tables->entry->point);
  }

  // The height at which bone is first entered going up from `depth` mm under the reference's outer
  // surface at q: the inner table, or a wall that overhangs the defect (a bevel wider inside). nullopt
  // where the reference has no surface there, the ray starts in bone, or meets none below the reference.
  std::optional<double> undersideHeight(const Eigen::Vector2d& q, double depth) const {
    const auto top = referenceTable(q, MarkerSide::Outside);
    if (!top) return std::nullopt;
    const double topHeight = patch_.height(top->point);
    const auto hit = skull_.firstHit(patch_.lift(q, topHeight - depth), patch_.axis, depth + kWallAbove);
    if (!hit || hit->normal.dot(patch_.axis) >= 0.0) return std::nullopt;
    return patch_.height(hit->point);
  }

  // The top of the skull's bone under q when it lies between the heights `low` and `high`: the
  // defect's wall under the implant. `high` when the ray is in bone already there.
  std::optional<double> boneTopBetween(const Eigen::Vector2d& q, double low, double high) const {
    for (const SurfaceHit& hit : hitsOn(skull_, q)) {
      const double h = patch_.height(hit.point);
      if (h > high) continue;
      if (h < low) return std::nullopt;
      return hit.normal.dot(patch_.axis) > 0.0 ? h : high;
    }
    return std::nullopt;
  }

  // How much shorter the bone's true thickness is than its length along the axis under q: the cosine
  // of the reference's tilt there, from its slope over kSlopeReach either side (a mirrored reference's
  // facets are stair-stepped, and the guide sphere can be tilted more than a flat bone such as the
  // occipital squama: measured in bench/implant_accuracy). The guide's tilt where the reference ends.
  double tiltCosine(const Eigen::Vector2d& q) const {
    std::array<double, 4> heights{};
    const std::array<Eigen::Vector2d, 4> offsets = {Eigen::Vector2d(kSlopeReach, 0.0), Eigen::Vector2d(-kSlopeReach, 0.0),
                                                   Eigen::Vector2d(0.0, kSlopeReach), Eigen::Vector2d(0.0, -kSlopeReach)};
    bool covered = true;
    for (std::size_t i = 0; i < offsets.size() && covered; ++i) {
      const auto tables = surfaceAt(reference_, q + offsets[i]);
      covered = tables.has_value();
      if (covered) heights[i] = -tables->outer->distance;
    }
    if (covered) {
      const Eigen::Vector2d slope((heights[0] - heights[1]) / (2.0 * kSlopeReach), (heights[2] - heights[3]) / (2.0 * kSlopeReach));
      return std::max(0.2, 1.0 / std::sqrt(1.0 + slope.squaredNorm()));
    }
    const auto guide = surfaceAt(guide_, q);
    return guide ? std::max(0.2, std::abs(guide->outer->normal.dot(patch_.axis))) : 1.0;
  }

 private:
  // The skull's bone under q that begins near the guide; nullopt where the guide has no surface.
  std::optional<detail::BoneTables> skullNearGuide(const Eigen::Vector2d& q) const {
    const auto guide = surfaceAt(guide_, q);
    if (!guide) return std::nullopt;
    return skullNear(q, guide->outer->distance, guideTolerance_);
  }

  // The skull's bone entered within `tolerance` of `distance` along the ray through q.
  detail::BoneTables skullNear(const Eigen::Vector2d& q, double distance, double tolerance) const {
    return detail::boneTablesAlong(hitsOn(skull_, q), patch_.axis, distance - tolerance, distance + tolerance, options_.maxBoneThickness);
  }

  std::optional<detail::BoneTables> surfaceAt(const SurfaceIndex& surface, const Eigen::Vector2d& q) const {
    detail::BoneTables tables = detail::boneTablesAlong(hitsOn(surface, q), patch_.axis, kRayStart - options_.patchDepth,
                                                        kRayStart + options_.patchDepth, options_.maxBoneThickness);
    if (!tables.entry) return std::nullopt;
    tables.outer = tables.entry;
    return tables;
  }

  std::vector<SurfaceHit> hitsOn(const SurfaceIndex& index, const Eigen::Vector2d& q) const {
    return index.allHits(origin(q), -patch_.axis, kRayStart + 400.0);
  }

  const SurfaceIndex& skull_;
  const SurfaceIndex& reference_;
  const SurfaceIndex& guide_;
  const DefectPatch& patch_;
  const MarkerProposalOptions& options_;
  double guideTolerance_;
};

Eigen::Vector2d direction(double angle) { return {std::cos(angle), std::sin(angle)}; }

// Walks out from the centre along one direction of the parameter plane to where the skull's outer
// table begins, and returns the distance from the centre, refined by bisection; -1 when no bone is found.
double borderDistance(const RayProbe& probe, double angle, double limit) {
  const Eigen::Vector2d d = direction(angle);
  auto present = [&](double rho) { return probe.outerTable(rho * d).has_value(); };
  double previous = 0.0;
  for (double rho = kRadialStep; rho <= limit; rho += kRadialStep) {
    if (!present(rho)) {
      previous = rho;
      continue;
    }
    bool solid = true;
    for (double ahead = 0.5; ahead <= kSolidRun && solid; ahead += 0.5) solid = present(rho + ahead);
    if (!solid) {
      previous = rho;
      continue;
    }
    double low = previous, high = rho;
    for (int i = 0; i < kBisections; ++i) {
      const double middle = 0.5 * (low + high);
      (present(middle) ? high : low) = middle;
    }
    return high;
  }
  return -1.0;
}

// Where a table begins beyond a border point found where bone begins: out along the direction the
// heights of the first bone met (from above: the outer table; from below: the inner one) follow the
// defect's wall (bevelled, carved, ragged) until they run parallel to the reference, which follows
// the table's curve. nullopt when they never do.
struct Rim {
  Eigen::Vector2d at;
  double height;  // of the table at the rim
};

using BoneHeight = std::function<std::optional<double>(const Eigen::Vector2d&)>;

std::optional<Rim> rimBeyond(const RayProbe& probe, const DefectPatch& patch, const Eigen::Vector2d& start, const BoneHeight& boneHeight) {
  const Eigen::Vector2d d = start.normalized();
  const double rho0 = start.norm();
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> rho, bone, table;
  for (double r = rho0; r <= rho0 + kWallReach + 1e-9; r += kRimStep) {
    rho.push_back(r);
    const auto h = boneHeight(r * d);
    bone.push_back(h ? *h : kNone);
    const auto reference = probe.referenceTable(r * d, MarkerSide::Outside);
    table.push_back(reference ? patch.height(reference->point) : kNone);
  }
  // Out from where bone begins, the first place from which the bone keeps one height over the
  // reference (it runs parallel to it: the table) for kOnTable mm, within kRimDrop (a voxel's stair).
  const int m = static_cast<int>(rho.size()), run = static_cast<int>(std::lround(kOnTable / kRimStep));
  for (int i = 0; i + run <= m; ++i) {
    std::vector<double> misfit;
    for (int j = i; j < i + run; ++j) {
      const auto k = static_cast<std::size_t>(j);
      if (!std::isfinite(bone[k]) || !std::isfinite(table[k])) break;
      misfit.push_back(bone[k] - table[k]);
    }
    if (static_cast<int>(misfit.size()) < run) continue;
    const auto [low, high] = std::minmax_element(misfit.begin(), misfit.end());
    if (*high - *low > kRimDrop) continue;
    const auto k = static_cast<std::size_t>(i);
    return Rim{rho[k] * d, table[k] + detail::median(misfit)};
  }
  return std::nullopt;
}

// Moves each border point with a rim onto it and returns the rims' heights. A wall is as wide as its
// neighbours: a rim found much farther out than those beside it is a groove or a fold of the bone
// beyond, not the wall's edge (it made a spike of the border); it takes their width and height.
std::vector<std::optional<double>> placeOnRims(Polygon& points, const Polygon& begins, const std::vector<std::optional<Rim>>& rims) {
  const std::size_t n = points.size();
  std::vector<std::optional<double>> heights(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (!rims[k]) continue;
    std::vector<double> widths;
    for (std::size_t step = 0; step <= 2 * kRimNeighbours; ++step) {  // k - kRimNeighbours .. k + kRimNeighbours, round the border
      const std::size_t i = (k + n + step - kRimNeighbours) % n;
      if (rims[i]) widths.push_back(rims[i]->at.norm() - begins[i].norm());
    }
    const double width = rims[k]->at.norm() - begins[k].norm(), usual = detail::median(widths);
    if (width > usual + kRimOutlier) {
      const Rim& before = rims[(k + n - 1) % n].value_or(*rims[k]);
      const Rim& after = rims[(k + 1) % n].value_or(*rims[k]);
      points[k] = (begins[k].norm() + usual) * begins[k].normalized();
      heights[k] = 0.5 * (before.height + after.height);
      continue;
    }
    points[k] = rims[k]->at;
    heights[k] = rims[k]->height;
  }
  return heights;
}

// The border's points moved out along the defect's wall onto the outer table's rims, found from
// above (placeOnRims; a point that is open or has no rim stays), and the rims' heights.
Polygon outerRims(const RayProbe& probe, const DefectPatch& patch, const DefectBorder& border, std::vector<std::optional<double>>& heights) {
  const BoneHeight fromAbove = [&](const Eigen::Vector2d& q) { return probe.entryHeight(q); };
  std::vector<std::optional<Rim>> rims(border.points.size());
  for (std::size_t k = 0; k < border.points.size(); ++k)
    if (!border.open[k]) rims[k] = rimBeyond(probe, patch, border.points[k], fromAbove);
  Polygon points = border.points;
  heights = placeOnRims(points, border.points, rims);
  return points;
}

// The outer table's border at `count` equal angles about the axis. A direction without bone is open
// to a natural opening (the orbit, the skull base) or to the edge of the scan: its border point is
// interpolated between the nearest closed directions, and the implant follows the reference there.
DefectBorder outerBorder(const RayProbe& probe, int count, const MarkerProposalOptions& options, const DefectPatch& patch) {
  DefectBorder border;
  std::vector<double> rho(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    rho[static_cast<std::size_t>(k)] = borderDistance(probe, 2.0 * std::numbers::pi * k / count, options.searchRadius);
    border.open.push_back(rho[static_cast<std::size_t>(k)] < 0.0);
  }
  const auto openCount = std::count(border.open.begin(), border.open.end(), true);
  // Bone right at the centre on every side: the centre is on intact bone (beside a hole, or where
  // there is none), and the "implant" would be a crumb.
  const double widest = *std::max_element(rho.begin(), rho.end());
  if (openCount == 0 && widest < kSmallestHoleRadius) {
    const Eigen::Vector3d centre = patch.lift(Eigen::Vector2d::Zero(), 0.0);
    throw Error(fmt::format("implant markers: the bone is intact at the defect centre ({:.1f}, {:.1f}, {:.1f}): the outer table begins within "
                            "{:.1f} mm of it on every side; give a centre inside the hole",
                            centre.x(), centre.y(), centre.z(), kSmallestHoleRadius));
  }
  if (openCount > options.maxOpenFraction * count) {
    int first = 0;
    while (!border.open[static_cast<std::size_t>(first)]) ++first;
    const Eigen::Vector3d toward = patch.lift(options.searchRadius * direction(2.0 * std::numbers::pi * first / count), 0.0);
    throw Error(fmt::format("implant markers: no outer-table bone found within {:.0f} mm of the defect centre in {} of {} directions, "
                            "first toward ({:.1f}, {:.1f}, {:.1f}): the centre is off the defect, or the defect is open to the "
                            "edge of the skull over more than {:.0f}% of its border",
                            options.searchRadius, openCount, count, toward.x(), toward.y(), toward.z(), 100.0 * options.maxOpenFraction));
  }
  for (int k = 0; k < count; ++k) {
    double r = rho[static_cast<std::size_t>(k)];
    if (r < 0.0) {
      int before = 1, after = 1;  // steps to the nearest closed direction on either side
      while (rho[static_cast<std::size_t>((k - before + count) % count)] < 0.0) ++before;
      while (rho[static_cast<std::size_t>((k + after) % count)] < 0.0) ++after;
      const double a = rho[static_cast<std::size_t>((k - before + count) % count)], b = rho[static_cast<std::size_t>((k + after) % count)];
      r = a + (b - a) * before / static_cast<double>(before + after);
    }
    border.points.push_back(r * direction(2.0 * std::numbers::pi * k / count));
  }
  return border;
}

double perimeter(const Polygon& polygon) {
  double length = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) length += (polygon[(i + 1) % polygon.size()] - polygon[i]).norm();
  return length;
}

// The border with one edge marker every `spacing` mm: a coarse walk gives the perimeter.
DefectBorder traceBorder(const RayProbe& probe, const MarkerProposalOptions& options, const DefectPatch& patch) {
  const Polygon coarse = outerBorder(probe, 36, options, patch).points;
  return outerBorder(probe, std::max(12, static_cast<int>(std::lround(perimeter(coarse) / options.spacing))), options, patch);
}

bool insidePolygon(const Polygon& polygon, const Eigen::Vector2d& p) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Eigen::Vector2d &a = polygon[i], &b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

double distanceToPolygon(const Polygon& polygon, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    const double t = std::clamp((p - a).dot(b - a) / std::max((b - a).squaredNorm(), 1e-18), 0.0, 1.0);
    best = std::min(best, (a + t * (b - a) - p).norm());
  }
  return best;
}

// Moves every vertex inward (the polygon is counter-clockwise) by `distance` along its bisector.
Polygon shrunk(const Polygon& polygon, double distance) {
  if (distance <= 0.0) return polygon;
  Polygon result(polygon.size());
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d previous = polygon[(i + polygon.size() - 1) % polygon.size()], next = polygon[(i + 1) % polygon.size()];
    const Eigen::Vector2d tangent = (next - previous).normalized();
    result[i] = polygon[i] + distance * Eigen::Vector2d(-tangent.y(), tangent.x());
  }
  return result;
}

// A triangular lattice of `spacing` clipped to the polygon, half a spacing clear of its edges.
std::vector<Eigen::Vector2d> latticeInside(const Polygon& polygon, double spacing) {
  Eigen::Vector2d low = polygon.front(), high = polygon.front();
  for (const Eigen::Vector2d& p : polygon) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  std::vector<Eigen::Vector2d> points;
  const double rowStep = spacing * std::sqrt(3.0) / 2.0;
  int row = 0;
  for (double y = low.y() + 0.5 * rowStep; y < high.y(); y += rowStep, ++row) {
    for (double x = low.x() + (row % 2 == 0 ? 0.0 : 0.5 * spacing); x < high.x(); x += spacing) {
      const Eigen::Vector2d p(x, y);
      if (insidePolygon(polygon, p) && distanceToPolygon(polygon, p) > 0.5 * spacing) points.push_back(p);
    }
  }
  return points;
}

// Inverse-square-distance interpolation of values known at border points.
double interpolatedAt(const std::vector<std::pair<Eigen::Vector2d, double>>& known, const Eigen::Vector2d& q) {
  double sum = 0.0, weights = 0.0;
  for (const auto& [at, value] : known) {
    const double w = 1.0 / std::max((q - at).squaredNorm(), 1e-6);
    sum += w * value;
    weights += w;
  }
  return weights > 0.0 ? sum / weights : 0.0;
}

std::size_t nearestIndex(const Polygon& polygon, const Eigen::Vector2d& p) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < polygon.size(); ++i)
    if ((polygon[i] - p).squaredNorm() < (polygon[best] - p).squaredNorm()) best = i;
  return best;
}

// The points in order, each kept only when it is at least `gap` from every point kept before it.
std::vector<Eigen::Vector2d> spreadApart(const std::vector<Eigen::Vector2d>& points, double gap) {
  std::vector<Eigen::Vector2d> kept;
  for (const Eigen::Vector2d& p : points)
    if (std::none_of(kept.begin(), kept.end(), [&](const Eigen::Vector2d& k) { return (k - p).squaredNorm() < gap * gap; }))
      kept.push_back(p);
  return kept;
}

}  // namespace

double DefectBorder::radiusMax() const {
  double radius = 0.0;
  for (const Eigen::Vector2d& p : points) radius = std::max(radius, p.norm());
  return radius;
}

double DefectBorder::rimRadiusMax() const {
  if (rims.size() != points.size()) return radiusMax();
  // The wall's usual width: one rim found far out (a groove in the bone beyond) must not widen it.
  std::vector<double> widths;
  for (std::size_t k = 0; k < points.size(); ++k)
    if (!open[k]) widths.push_back(rims[k].norm() - points[k].norm());
  return radiusMax() + std::max(0.0, detail::median(widths));
}

Eigen::Vector2d DefectBorder::centroid() const {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : points) sum += p;
  return points.empty() ? sum : Eigen::Vector2d(sum / static_cast<double>(points.size()));
}

DefectBorder traceDefectBorder(const SurfaceIndex& skull, const SurfaceIndex& guide, const DefectPatch& patch,
                               const MarkerProposalOptions& options) {
  if (!(options.spacing > 0.0)) throw Error(fmt::format("implant markers: the spacing must be positive, not {} mm", options.spacing));
  const RayProbe probe(skull, guide, patch, options, &guide);
  DefectBorder border = traceBorder(probe, options, patch);
  std::vector<std::optional<double>> heights;
  border.rims = outerRims(probe, patch, border, heights);
  return border;
}

std::vector<ImplantMarker> markersOf(const std::vector<ImplantMarker>& markers, MarkerSide side) {
  std::vector<ImplantMarker> result;
  for (MarkerKind kind : {MarkerKind::Edge, MarkerKind::Surface})
    for (const ImplantMarker& marker : markers)
      if (marker.side == side && marker.kind == kind) result.push_back(marker);
  return result;
}

MarkerProposal proposeMarkers(const SurfaceIndex& skull, const SurfaceIndex& referenceSurface, const DefectPatch& patch,
                              const MarkerProposalOptions& options, const SurfaceIndex* borderGuide) {
  if (!(options.spacing > 0.0)) throw Error(fmt::format("implant markers: the spacing must be positive, not {} mm", options.spacing));
  if (options.clearance < 0.0) throw Error(fmt::format("implant markers: the clearance must not be negative ({} mm)", options.clearance));
  const RayProbe probe(skull, referenceSurface, patch, options, borderGuide);
  if (!probe.referenceAt(Eigen::Vector2d::Zero()))
    throw Error("implant markers: the template surface does not pass over the defect centre; it does not cover the defect");
  auto noSurface = [&](MarkerSide side, const Eigen::Vector2d& q) {
    const Eigen::Vector3d where = patch.lift(q, 0.0);
    return Error(fmt::format("implant markers: no {} surface under the border at ({:.1f}, {:.1f}, {:.1f})", markerSideName(side),
                             where.x(), where.y(), where.z()));
  };

  // The border: where bone begins, then out along the defect's wall (bevelled, carved, ragged) to
  // where the outer table begins, the rim. The implant covers everything inside the rim.
  DefectBorder outer = traceBorder(probe, options, patch);
  const std::size_t n = outer.points.size();
  const Polygon begins = outer.points;  // where bone begins: the walls' widths are measured from it
  std::vector<std::optional<double>> rimHeight;
  outer.points = outerRims(probe, patch, outer, rimHeight);
  const Polygon& border = outer.points;
  MarkerProposal proposal;
  proposal.openBorderFraction = static_cast<double>(std::count(outer.open.begin(), outer.open.end(), true)) / static_cast<double>(n);

  // The bone's thickness a little outside the rim, where the skull is whole, at each border point.
  std::vector<std::optional<double>> thicknessAt(n);
  std::vector<double> thickness;
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d q = border[k] + 3.0 * border[k].normalized();
    if (const auto expected = probe.referenceAt(q)) {
      const detail::BoneTables tables = probe.skullAt(q, expected->outer->distance);
      // Along the ray the bone looks thicker where it is tilted: the outer table's normal corrects it.
      if (tables.outer && tables.inner) {
        thicknessAt[k] = (tables.inner->distance - tables.outer->distance) * std::abs(tables.outer->normal.dot(patch.axis));
        thickness.push_back(*thicknessAt[k]);
      }
    }
  }
  proposal.medianBoneThickness = detail::median(thickness);

  // The outside edge: on the rim, at the height of the outer table there (a ray right at the rim
  // grazes the rounded edge of the cut); on the reference where the border is open or kept clear.
  const Polygon implantBorder = shrunk(border, options.clearance);
  std::vector<Eigen::Vector3d> outsideEdge;
  for (std::size_t k = 0; k < n; ++k) {
    if (options.clearance > 0.0 || outer.open[k] || !rimHeight[k]) {
      const auto hit = probe.referenceTable(implantBorder[k], MarkerSide::Outside);
      if (!hit && !outer.open[k] && options.clearance <= 0.0)  // beyond the reference: on the bone where it begins
        if (const auto bone = probe.entryHeight(border[k])) {
          outsideEdge.push_back(patch.lift(border[k], *bone));
          continue;
        }
      if (!hit) throw noSurface(MarkerSide::Outside, border[k]);
      outsideEdge.push_back(options.clearance > 0.0 || outer.open[k] ? hit->point : patch.lift(border[k], patch.height(hit->point)));
      continue;
    }
    outsideEdge.push_back(patch.lift(border[k], *rimHeight[k]));
  }

  // The reference never fits the skull exactly: its misfit along the axis at the border, measured
  // under each edge marker, is spread over the defect by inverse-square-distance weights, so the
  // surface meets the border instead of stepping to it. This is the "fitting of the reference into
  // the defect" that the surface markers do in the paper.
  std::vector<std::pair<Eigen::Vector2d, double>> outsideMisfit;
  if (options.blendReferenceToBorder)
    for (const Eigen::Vector3d& p : outsideEdge)
      if (const auto beneath = probe.referenceTable(patch.flatten(p), MarkerSide::Outside))
        outsideMisfit.emplace_back(patch.flatten(p), patch.height(p) - patch.height(beneath->point));
  auto outsideHeight = [&](const Eigen::Vector2d& q) -> std::optional<double> {
    const auto hit = probe.referenceTable(q, MarkerSide::Outside);
    if (!hit) return std::nullopt;
    return patch.height(hit->point) + interpolatedAt(outsideMisfit, q);
  };

  // Where the markers go across the patch: the same places for the outside and the inside, so that
  // both surfaces are triangulated alike and cannot cross between markers. The lattice first (the
  // markers a user drags across the defect), then a row just inside the border along the defect's wall.
  std::vector<Eigen::Vector2d> places;
  for (const Eigen::Vector2d& q : latticeInside(implantBorder, options.spacing))
    if (distanceToPolygon(implantBorder, q) > kWallRow + 0.5 * options.spacing) places.push_back(q);
  for (const Eigen::Vector2d& q : shrunk(implantBorder, kWallRow))
    if (insidePolygon(implantBorder, q) && distanceToPolygon(implantBorder, q) > 0.5 * kWallRow) places.push_back(q);
  places = spreadApart(places, kMinimumMarkerGap);

  // The outside surface over each place; a few places may fall in a small hole of the reference
  // (thin bone the segmentation lost): they are left out and the triangulation bridges them.
  std::vector<Eigen::Vector2d> covered;
  std::vector<double> top;
  std::optional<Eigen::Vector2d> firstGap;
  for (const Eigen::Vector2d& q : places) {
    if (const auto h = outsideHeight(q)) {
      covered.push_back(q);
      top.push_back(*h);
    } else if (distanceToPolygon(implantBorder, q) <= kWallRow + 1e-6) {
      // Along the wall, where the reference ends short of the rim: as high as the rim beside it.
      covered.push_back(q);
      top.push_back(patch.height(outsideEdge[nearestIndex(implantBorder, q)]));
    } else if (!firstGap) {
      firstGap = q;
    }
  }
  const std::size_t uncovered = places.size() - covered.size();
  if (static_cast<double>(uncovered) > options.maxUncoveredFraction * static_cast<double>(places.size())) {
    const Eigen::Vector3d where = patch.lift(*firstGap, 0.0);
    throw Error(fmt::format("implant markers: the template has no outside surface over {} of {} places in the defect (first at "
                            "({:.1f}, {:.1f}, {:.1f})): it does not cover the defect",
                            uncovered, places.size(), where.x(), where.y(), where.z()));
  }
  int serial = 0;
  auto add = [&](MarkerKind kind, MarkerSide side, const Eigen::Vector3d& position) {
    proposal.markers.push_back({fmt::format("marker-{}", ++serial), kind, side, position});
  };
  for (const Eigen::Vector3d& p : outsideEdge) add(MarkerKind::Edge, MarkerSide::Outside, p);
  for (std::size_t i = 0; i < covered.size(); ++i) add(MarkerKind::Surface, MarkerSide::Outside, patch.lift(covered[i], top[i]));
  if (!options.proposeInside) return proposal;

  // The inside's border: where the inner table begins, found from below the way the rim was from
  // above, so that the implant's side follows the defect's wall from rim to rim: narrower inside on a
  // wall bevelled outward or carved by a ball, wider inside under a wall that overhangs the defect.
  // Where it is not found (the border is open there), the inside edge lies under the outside one.
  const double undersideDepth = options.maxBoneThickness;
  const BoneHeight fromBelow = [&](const Eigen::Vector2d& q) { return probe.undersideHeight(q, undersideDepth); };
  std::vector<std::optional<Rim>> innerRims(n);
  for (std::size_t k = 0; k < n; ++k)
    if (options.insideFollowsWall && !outer.open[k]) innerRims[k] = rimBeyond(probe, patch, std::max(begins[k].norm() - kInnerRimBack, kRimStep) * begins[k].normalized(), fromBelow);
  Polygon innerPoints = border;
  const std::vector<std::optional<double>> innerRimHeight = placeOnRims(innerPoints, begins, innerRims);
  const Polygon innerBorder = shrunk(innerPoints, options.clearance);

  // The bone's thickness at each border point: at the inner rim, from the outside surface above it to
  // the inner table there (along the true normal); where there is none, a little outside the rim.
  std::vector<std::pair<Eigen::Vector2d, double>> borderThickness;
  for (std::size_t k = 0; k < n; ++k) {
    std::optional<double> at = thicknessAt[k];
    if (innerRimHeight[k])
      if (const auto top = outsideHeight(innerPoints[k]); top && *top - *innerRimHeight[k] >= options.minimumThickness)
        at = (*top - *innerRimHeight[k]) * probe.tiltCosine(innerPoints[k]);
    borderThickness.emplace_back(innerPoints[k], at.value_or(proposal.medianBoneThickness));
  }
  // Reported as the border's thickness: what the inside follows (3 mm beyond the rim the bone can
  // still be thinned by a wall that overhangs the defect).
  std::vector<double> followed;
  for (const auto& [at, value] : borderThickness) followed.push_back(value);
  proposal.medianBoneThickness = detail::median(followed);

  // The inside: under the outside by the bone's thickness at the border, interpolated across the
  // defect (or on the reference's inner table), but never below bone the skull still has there: on
  // a wall the inside's border does not reach the implant rests on the wall, so it fills the defect
  // as the missing bone did and never reaches into the bone.
  std::vector<std::pair<Eigen::Vector2d, double>> insideMisfit;
  if (options.insideSurface == InsideSurface::Reference && options.blendReferenceToBorder)
    for (std::size_t k = 0; k < n; ++k)
      if (const auto beneath = probe.referenceTable(border[k], MarkerSide::Inside))
        insideMisfit.emplace_back(border[k], (patch.height(outsideEdge[k]) - borderThickness[k].second) - patch.height(beneath->point));
  auto bottomAt = [&](const Eigen::Vector2d& q, double topHeight, const std::optional<Eigen::Vector2d>& wallProbe) -> std::optional<double> {
    double h = 0.0;
    if (options.insideSurface == InsideSurface::Reference) {
      const auto hit = probe.referenceTable(q, MarkerSide::Inside);
      if (!hit) return std::nullopt;
      h = patch.height(hit->point) + interpolatedAt(insideMisfit, q);
    } else {
      h = topHeight - std::max(options.minimumThickness, interpolatedAt(borderThickness, q) / probe.tiltCosine(q));
    }
    if (!wallProbe) return h;  // under an overhang: the bone above is the wall's, not the implant's top
    if (const auto wall = probe.boneTopBetween(*wallProbe, h, topHeight + kWallAbove)) h = std::max(h, *wall + options.clearance);
    return std::min(h, topHeight - options.minimumThickness);
  };
  auto addInside = [&](MarkerKind kind, const Eigen::Vector2d& q, const std::optional<double>& height) {
    if (!height) throw noSurface(MarkerSide::Inside, q);
    add(kind, MarkerSide::Inside, patch.lift(q, *height));
  };
  for (std::size_t k = 0; k < n; ++k) {
    if (innerRimHeight[k]) {
      add(MarkerKind::Edge, MarkerSide::Inside, patch.lift(innerBorder[k], *innerRimHeight[k]));
      continue;
    }
    // Just inside the rim: at the rim itself the ray meets the rim's own edge.
    const Eigen::Vector2d inward = implantBorder[k] - kRimInset * border[k].normalized();
    addInside(MarkerKind::Edge, implantBorder[k], bottomAt(implantBorder[k], patch.height(outsideEdge[k]), inward));
  }
  // The outside's places that lie within the inside's border, then a row along the inside's border.
  std::vector<Eigen::Vector2d> insidePlaces;
  for (std::size_t i = 0; i < covered.size(); ++i) {
    if (!insidePolygon(innerBorder, covered[i]) || distanceToPolygon(innerBorder, covered[i]) <= 0.5 * kWallRow) continue;
    addInside(MarkerKind::Surface, covered[i], bottomAt(covered[i], top[i], covered[i]));
    insidePlaces.push_back(covered[i]);
  }
  const std::size_t shared = insidePlaces.size();
  for (const Eigen::Vector2d& q : shrunk(innerBorder, kWallRow))
    if (insidePolygon(innerBorder, q) && distanceToPolygon(innerBorder, q) > 0.5 * kWallRow) insidePlaces.push_back(q);
  insidePlaces = spreadApart(insidePlaces, kMinimumMarkerGap);
  for (std::size_t i = shared; i < insidePlaces.size(); ++i) {
    const Eigen::Vector2d& q = insidePlaces[i];
    const std::size_t k = nearestIndex(innerBorder, q);
    const auto above = outsideHeight(q);
    if (!above && innerRimHeight[k]) {  // beyond the reference: as high as the inside's edge beside it
      add(MarkerKind::Surface, MarkerSide::Inside, patch.lift(q, *innerRimHeight[k]));
      continue;
    }
    if (!above) throw noSurface(MarkerSide::Inside, q);
    addInside(MarkerKind::Surface, q, bottomAt(q, *above, std::nullopt));
  }
  return proposal;
}

void keepInsideOutOfBone(std::vector<ImplantMarker>& smoothed, const SurfaceIndex& skull, const DefectPatch& patch,
                         double minimumThickness, double clearance) {
  // The outside height at each place, by the place's position on the patch to 1 µm.
  auto key = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector2d q = patch.flatten(p);
    return std::make_pair(std::llround(q.x() * 1e3), std::llround(q.y() * 1e3));
  };
  std::map<std::pair<long long, long long>, double> outsideHeight;
  for (const ImplantMarker& marker : smoothed)
    if (marker.side == MarkerSide::Outside) outsideHeight[key(marker.position)] = patch.height(marker.position);
  for (ImplantMarker& marker : smoothed) {
    if (marker.side != MarkerSide::Inside) continue;
    const auto above = outsideHeight.find(key(marker.position));
    double h = patch.height(marker.position);
    // Smoothing leaves edge markers where they are; a surface marker it lowered into the bone of
    // the defect's wall goes back up onto it, as proposeMarkers placed it.
    if (marker.kind == MarkerKind::Surface && above != outsideHeight.end()) {
      const double top = above->second + kWallAbove;
      const Eigen::Vector3d from = marker.position + (top - h) * patch.axis;
      for (const SurfaceHit& hit : skull.allHits(from, -patch.axis, top - h)) {
        h = hit.normal.dot(patch.axis) > 0.0 ? std::max(h, patch.height(hit.point) + clearance) : top;
        break;
      }
    }
    if (above != outsideHeight.end()) h = std::min(h, above->second - minimumThickness);
    marker.position += (h - patch.height(marker.position)) * patch.axis;
  }
}

void checkMarkersOnSurfaces(const std::vector<ImplantMarker>& markers, const SurfaceIndex& skull,
                            const SurfaceIndex& referenceSurface, double tolerance) {
  for (const ImplantMarker& marker : markers) {
    if (!marker.position.allFinite())
      throw Error(fmt::format("implant marker {}: its position is not three finite numbers", marker.id));
    auto distanceTo = [&](const SurfaceIndex& surface) {
      const auto nearest = surface.closestPoint(marker.position, tolerance + 1.0);
      return nearest ? nearest->distance : std::numeric_limits<double>::infinity();
    };
    double distance = distanceTo(referenceSurface);
    if (marker.kind == MarkerKind::Edge) distance = std::min(distance, distanceTo(skull));
    if (distance > tolerance)
      throw Error(fmt::format("implant marker {} ({} {}) at ({:.1f}, {:.1f}, {:.1f}) is {} from its surface (more than {} mm)",
                              marker.id, markerSideName(marker.side), markerKindName(marker.kind), marker.position.x(),
                              marker.position.y(), marker.position.z(),
                              !std::isfinite(distance) ? fmt::format("over {:.0f} mm", tolerance + 1.0) : fmt::format("{:.2f} mm", distance),
                              tolerance));
  }
}

}  // namespace calvaria
