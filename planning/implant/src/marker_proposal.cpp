// Automatic marker placement: a defect needs no clicks.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "bone_tables.hpp"
#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/implant/marker_proposal.hpp"
#include "percentile.hpp"

namespace calvaria {
namespace {

constexpr double kRayStart = 60.0;   // mm above the patch centre where the marker rays start
constexpr double kRadialStep = 1.0;  // mm between probes when walking out to the border
constexpr int kBisections = 7;       // refine the border to kRadialStep / 2^7 < 0.01 mm
constexpr double kRimStep = 0.5;     // mm beyond the border where the edge markers take their height
constexpr double kTableJump = 2.0;   // mm of height between the two rim probes that is no longer one table
constexpr double kSolidRun = 2.0;    // mm of bone that must follow the border (ignores loose specks in the hole)
constexpr double kSlopeReach = 3.0;  // mm either side of a point over which the reference's tilt is taken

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

  // The skull's outer (or inner) table under q, in the bone that begins near the guide.
  std::optional<SurfaceHit> skullTable(const Eigen::Vector2d& q, MarkerSide side) const {
    const auto guide = surfaceAt(guide_, q);
    if (!guide) return std::nullopt;
    const detail::BoneTables tables = skullNear(q, guide->outer->distance, guideTolerance_);
    return side == MarkerSide::Outside ? tables.outer : tables.inner;
  }

  std::optional<SurfaceHit> referenceTable(const Eigen::Vector2d& q, MarkerSide side) const {
    const auto tables = referenceAt(q);
    if (!tables) return std::nullopt;
    return side == MarkerSide::Outside ? tables->outer : tables->inner;
  }

  Eigen::Vector3d origin(const Eigen::Vector2d& q) const { return patch_.lift(q, kRayStart); }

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

// Walks out from the centre along one direction of the parameter plane to where the skull's table
// begins, and returns the distance from the centre, refined by bisection; -1 when no bone is found.
double borderDistance(const RayProbe& probe, double angle, MarkerSide side, double limit) {
  const Eigen::Vector2d d = direction(angle);
  auto present = [&](double rho) { return probe.skullTable(rho * d, side).has_value(); };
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

// The outer table's border at `count` equal angles about the axis. A direction without bone is open
// to a natural opening (the orbit, the skull base) or to the edge of the scan: its border point is
// interpolated between the nearest closed directions, and the implant follows the reference there.
DefectBorder outerBorder(const RayProbe& probe, int count, const MarkerProposalOptions& options, const DefectPatch& patch) {
  DefectBorder border;
  std::vector<double> rho(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    rho[static_cast<std::size_t>(k)] = borderDistance(probe, 2.0 * std::numbers::pi * k / count, MarkerSide::Outside, options.searchRadius);
    border.open.push_back(rho[static_cast<std::size_t>(k)] < 0.0);
  }
  const auto openCount = std::count(border.open.begin(), border.open.end(), true);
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

// The skull's table at a border point, from two probes just beyond it extrapolated back to it, so
// that the bone's slope adds no bias; nullopt when either finds no table. Two inner-table probes
// more than kTableJump apart in height see two structures, not one table: the one that reads it
// higher stopped at a diploic cavity or the rounded edge of the cut (6.2 mm apart at one of 60
// inside edge markers of the demo's defect, extrapolated 6 mm off the bone), so the lower one alone.
std::optional<Eigen::Vector3d> tableAtRim(const RayProbe& probe, const DefectPatch& patch, const Eigen::Vector2d& at, MarkerSide side) {
  const Eigen::Vector2d outward = at.normalized();
  const auto near = probe.skullTable(at + kRimStep * outward, side);
  const auto far = probe.skullTable(at + 2.0 * kRimStep * outward, side);
  if (!near || !far) return std::nullopt;
  const double nearHeight = patch.height(near->point), farHeight = patch.height(far->point);
  if (side == MarkerSide::Inside && std::abs(nearHeight - farHeight) > kTableJump) return patch.lift(at, std::min(nearHeight, farHeight));
  return patch.lift(at, 2.0 * nearHeight - farHeight);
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

}  // namespace

double DefectBorder::radiusMax() const {
  double radius = 0.0;
  for (const Eigen::Vector2d& p : points) radius = std::max(radius, p.norm());
  return radius;
}

Eigen::Vector2d DefectBorder::centroid() const {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : points) sum += p;
  return points.empty() ? sum : Eigen::Vector2d(sum / static_cast<double>(points.size()));
}

DefectBorder traceDefectBorder(const SurfaceIndex& skull, const SurfaceIndex& guide, const DefectPatch& patch,
                               const MarkerProposalOptions& options) {
  if (!(options.spacing > 0.0)) throw Error(fmt::format("implant markers: the spacing must be positive, not {} mm", options.spacing));
  return traceBorder(RayProbe(skull, guide, patch, options, &guide), options, patch);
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

  MarkerProposal proposal;
  int serial = 0;
  auto add = [&](MarkerKind kind, MarkerSide side, const Eigen::Vector3d& position) {
    proposal.markers.push_back({fmt::format("marker-{}", ++serial), kind, side, position});
  };

  // The outside border and its edge markers.
  const DefectBorder outer = traceBorder(probe, options, patch);
  const Polygon& border = outer.points;
  // Bone thickness a little outside the border, where the skull is whole.
  std::vector<double> thickness;
  for (const Eigen::Vector2d& p : border) {
    const Eigen::Vector2d q = p + 3.0 * p.normalized();
    if (const auto expected = probe.referenceAt(q)) {
      const detail::BoneTables tables = probe.skullAt(q, expected->outer->distance);
      // Along the ray the bone looks thicker where it is tilted: the outer table's normal corrects it.
      if (tables.outer && tables.inner)
        thickness.push_back((tables.inner->distance - tables.outer->distance) * std::abs(tables.outer->normal.dot(patch.axis)));
    }
  }
  proposal.medianBoneThickness = detail::median(thickness);
  auto noSurface = [&](MarkerSide side, const Eigen::Vector2d& q) {
    const Eigen::Vector3d where = patch.lift(q, 0.0);
    return Error(fmt::format("implant markers: no {} surface under the border at ({:.1f}, {:.1f}, {:.1f})", markerSideName(side),
                             where.x(), where.y(), where.z()));
  };
  const Polygon outsideBorder = shrunk(border, options.clearance);
  std::vector<Eigen::Vector3d> outsideEdge;
  for (std::size_t k = 0; k < border.size(); ++k) {
    // On the reference when kept clear of the border or open there. Otherwise at the border, at the
    // height of the outer table just beyond it: a ray right at the rim grazes the rounded edge of
    // the cut, lower by a different amount at each marker, and the implant's edge would be jagged.
    if (options.clearance > 0.0 || outer.open[k]) {
      const auto hit = probe.referenceTable(outsideBorder[k], MarkerSide::Outside);
      if (!hit) throw noSurface(MarkerSide::Outside, border[k]);
      outsideEdge.push_back(hit->point);
      continue;
    }
    if (const auto rim = tableAtRim(probe, patch, border[k], MarkerSide::Outside)) {
      outsideEdge.push_back(*rim);
      continue;
    }
    const auto hit = probe.skullTable(border[k], MarkerSide::Outside);
    if (!hit) throw noSurface(MarkerSide::Outside, border[k]);
    outsideEdge.push_back(hit->point);
  }

  // The inside border: where the inner table begins, but never outside the outer border, so the
  // implant's side wall does not undercut the bone (where the inner table is missing under the rim,
  // thin bone lost in the segmentation, the inside follows the reference under the outer border).
  Polygon insideBorder;
  std::vector<Eigen::Vector3d> insideEdge;
  if (options.proposeInside) {
    for (std::size_t k = 0; k < border.size(); ++k) {
      const double angle = 2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(border.size());
      const double rho = borderDistance(probe, angle, MarkerSide::Inside, border[k].norm());
      const bool onBone = options.clearance <= 0.0 && !outer.open[k];
      const bool tableInside = onBone && rho >= 0.0;  // the inner table begins within the outer border
      Eigen::Vector2d q = (rho >= 0.0 ? rho : border[k].norm()) * direction(angle);
      // An inner table at or above the outer rim is a flake of the cut edge, not the inner table.
      auto belowRim = [&](const std::optional<Eigen::Vector3d>& p) {
        return p && patch.height(*p) <= patch.height(outsideEdge[k]) - options.minimumThickness ? p : std::nullopt;
      };
      auto onReference = [&](const Eigen::Vector2d& at) -> std::optional<Eigen::Vector3d> {
        if (const auto hit = probe.referenceTable(at, MarkerSide::Inside)) return belowRim(hit->point);
        return std::nullopt;
      };
      std::optional<Eigen::Vector3d> point;
      if (tableInside) {
        if (const auto hit = probe.skullTable(q, MarkerSide::Inside)) point = belowRim(hit->point);
      } else if (onBone) {
        // A cut wall as steep as the rays (a trephine cut along the axis) has its inner table just
        // beyond the outer border: taken there as the outside edge is. The reference's inner table
        // only where the rim has none: off the bone by a few mm at a large defect's border, it made
        // the 45 mm bifrontal implant 3 mm too thin (bench/implant_accuracy).
        point = belowRim(tableAtRim(probe, patch, border[k], MarkerSide::Inside));
        if (!point) point = onReference(q);
      } else {
        q -= options.clearance * direction(angle);
        point = onReference(q);
      }
      if (!point && proposal.medianBoneThickness > 0.0) point = outsideEdge[k] - proposal.medianBoneThickness * patch.axis;
      if (!point) throw noSurface(MarkerSide::Inside, q);
      insideBorder.push_back(q);
      insideEdge.push_back(*point);
    }
  }

  // The reference never fits the skull exactly: its misfit along the axis at the border, measured
  // under each edge marker, is spread over the defect by inverse-square-distance weights, so the
  // surface meets the border instead of stepping to it. This is the "fitting of the reference into
  // the defect" that the surface markers do in the paper.
  auto misfitOf = [&](const std::vector<Eigen::Vector3d>& edge, MarkerSide side) {
    std::vector<std::pair<Eigen::Vector2d, double>> misfit;
    if (options.blendReferenceToBorder)
      for (const Eigen::Vector3d& p : edge)
        if (const auto beneath = probe.referenceTable(patch.flatten(p), side))
          misfit.emplace_back(patch.flatten(p), patch.height(p) - patch.height(beneath->point));
    return misfit;
  };
  // Inverse-square-distance interpolation of values known at border points.
  auto interpolatedAt = [](const std::vector<std::pair<Eigen::Vector2d, double>>& misfit, const Eigen::Vector2d& q) {
    double sum = 0.0, weights = 0.0;
    for (const auto& [at, offset] : misfit) {
      const double w = 1.0 / std::max((q - at).squaredNorm(), 1e-6);
      sum += w * offset;
      weights += w;
    }
    return weights > 0.0 ? sum / weights : 0.0;
  };
  const auto outsideMisfit = misfitOf(outsideEdge, MarkerSide::Outside), insideMisfit = misfitOf(insideEdge, MarkerSide::Inside);
  // Where the outside surface will be over q: the reference there, moved by its misfit.
  auto outsideHeight = [&](const Eigen::Vector2d& q) -> std::optional<double> {
    const auto hit = probe.referenceTable(q, MarkerSide::Outside);
    if (!hit) return std::nullopt;
    return patch.height(hit->point) + interpolatedAt(outsideMisfit, q);
  };

  std::vector<MarkerSide> sides{MarkerSide::Outside};
  if (options.proposeInside) sides.push_back(MarkerSide::Inside);
  for (MarkerSide side : sides) {
    const bool outside = side == MarkerSide::Outside;
    const Polygon& implantBorder = outside ? outsideBorder : insideBorder;
    const std::vector<Eigen::Vector3d>& edge = outside ? outsideEdge : insideEdge;
    for (const Eigen::Vector3d& p : edge) add(MarkerKind::Edge, side, p);
    const auto& misfit = outside ? outsideMisfit : insideMisfit;
    // The bone's true thickness at each inside edge marker, under the outside surface to come.
    std::vector<std::pair<Eigen::Vector2d, double>> borderThickness;
    if (!outside && options.insideSurface == InsideSurface::BorderThickness)
      for (const Eigen::Vector3d& p : edge)
        if (const auto above = outsideHeight(patch.flatten(p)))
          borderThickness.emplace_back(patch.flatten(p), (*above - patch.height(p)) * probe.tiltCosine(patch.flatten(p)));
    // Surface markers. A few lattice points may fall in a small hole of the reference (thin bone the
    // segmentation lost); they are left out and the triangulation bridges them.
    const std::vector<Eigen::Vector2d> lattice = latticeInside(implantBorder, options.spacing);
    std::size_t uncovered = 0;
    std::optional<Eigen::Vector2d> firstGap;
    for (const Eigen::Vector2d& q : lattice) {
      if (!borderThickness.empty()) {
        if (const auto above = outsideHeight(q)) {
          const double thickness = std::max(options.minimumThickness, interpolatedAt(borderThickness, q) / probe.tiltCosine(q));
          add(MarkerKind::Surface, side, patch.lift(q, *above - thickness));
          continue;
        }
      }
      if (const std::optional<SurfaceHit> hit = probe.referenceTable(q, side)) {
        double h = patch.height(hit->point) + interpolatedAt(misfit, q);
        if (!outside)  // keep the inside at least the minimum thickness below the outside
          if (const auto above = outsideHeight(q)) h = std::min(h, *above - options.minimumThickness);
        add(MarkerKind::Surface, side, hit->point + (h - patch.height(hit->point)) * patch.axis);
      } else {
        ++uncovered;
        if (!firstGap) firstGap = q;
      }
    }
    if (static_cast<double>(uncovered) > options.maxUncoveredFraction * static_cast<double>(lattice.size())) {
      const Eigen::Vector3d where = patch.lift(*firstGap, 0.0);
      throw Error(fmt::format("implant markers: the template has no {} surface over {} of {} places in the defect (first at "
                              "({:.1f}, {:.1f}, {:.1f})): it does not cover the defect",
                              markerSideName(side), uncovered, lattice.size(), where.x(), where.y(), where.z()));
    }
  }
  return proposal;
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
