#include "calvaria/planning/ct/outer_contour_filter.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "calvaria/planning/common/error.hpp"

namespace calvaria {

namespace {

// The centroid of the regions the contours bound (counter-clockwise ones add, clockwise ones take away).
Eigen::Vector2d areaCentroid(const std::vector<const Contour2d*>& contours) {
  Eigen::Vector2d weighted = Eigen::Vector2d::Zero();
  double twiceArea = 0.0;
  for (const Contour2d* contour : contours)
    for (std::size_t i = 0, n = contour->size(); i < n; ++i) {
      const Eigen::Vector2d& a = (*contour)[i];
      const Eigen::Vector2d& b = (*contour)[(i + 1) % n];
      const double cross = a.x() * b.y() - b.x() * a.y();
      twiceArea += cross;
      weighted += cross * (a + b);
    }
  return weighted / (3.0 * twiceArea);
}

// Per ray (equal angles round `centre`), the farthest distance at which it crosses any contour; NaN
// where it crosses none, or where its farthest crossing is a bridge over a removed loop. Each segment is
// tested only against the rays whose angles it spans.
std::vector<double> outermostCrossings(const std::vector<const Contour2d*>& contours,
                                       const std::vector<const std::vector<char>*>& bridges, const Eigen::Vector2d& centre,
                                       int rays) {
  std::vector<double> farthest(static_cast<std::size_t>(rays), std::nan(""));
  std::vector<char> onBridge(static_cast<std::size_t>(rays), 0);
  const double raysPerRadian = rays / (2.0 * std::numbers::pi);
  for (std::size_t c = 0; c < contours.size(); ++c) {
    const Contour2d* contour = contours[c];
    for (std::size_t i = 0, n = contour->size(); i < n; ++i) {
      const bool bridge = (*bridges[c])[i] != 0;
      const Eigen::Vector2d a = (*contour)[i] - centre;
      const Eigen::Vector2d b = (*contour)[(i + 1) % n] - centre;
      double from = std::atan2(a.y(), a.x()) * raysPerRadian, to = std::atan2(b.y(), b.x()) * raysPerRadian;
      if (to < from) std::swap(from, to);
      if (to - from > 0.5 * rays) {  // the short way round passes the ray at angle π
        std::swap(from, to);
        to += rays;
      }
      const Eigen::Vector2d edge = b - a;
      for (long k = static_cast<long>(std::ceil(from)); k <= static_cast<long>(std::floor(to)); ++k) {
        const long ray = ((k % rays) + rays) % rays;
        const double angle = static_cast<double>(ray) / raysPerRadian;
        const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
        const double denominator = d.x() * edge.y() - d.y() * edge.x();
        if (std::abs(denominator) < 1e-15) continue;
        const double s = (d.y() * a.x() - d.x() * a.y()) / denominator;  // along the segment
        if (s < 0.0 || s > 1.0) continue;
        const double t = (a.x() * edge.y() - a.y() * edge.x()) / denominator;  // along the ray
        if (t <= 0.0) continue;
        double& best = farthest[static_cast<std::size_t>(ray)];
        if (std::isnan(best) || t > best) {
          best = t;
          onBridge[static_cast<std::size_t>(ray)] = bridge;
        }
      }
    }
  }
  for (std::size_t ray = 0; ray < farthest.size(); ++ray)
    if (onBridge[ray]) farthest[ray] = std::nan("");
  return farthest;
}

// Per ray, whether its point is left out: no bone on it, or on the wall beside a gap (the first
// gapMargin beside it, then each further one that lies wallDropMm nearer the centre than the next out).
std::vector<char> wallRaysBesideGaps(const std::vector<double>& farthest, const OuterContourOptions& options) {
  const long n = static_cast<long>(farthest.size());
  const auto at = [&](long k) { return farthest[static_cast<std::size_t>(((k % n) + n) % n)]; };
  std::vector<char> dropped(farthest.size(), 0);
  for (long k = 0; k < n; ++k) {
    if (!std::isnan(at(k))) continue;
    dropped[static_cast<std::size_t>(k)] = 1;
    for (const long step : {-1L, 1L}) {
      if (std::isnan(at(k + step))) continue;  // the gap goes on that way
      for (long m = 1; m <= options.wallRays; ++m) {
        const double here = at(k + step * m), further = at(k + step * (m + 1));
        if (std::isnan(here)) break;
        const bool onWall = m <= options.gapMargin || (!std::isnan(further) && here < further - options.wallDropMm);
        if (!onWall) break;
        dropped[static_cast<std::size_t>(((k + step * m) % n + n) % n)] = 1;
      }
    }
  }
  return dropped;
}

}  // namespace

OuterContourResult filterOuterContours(const ContourSet& set, const OuterContourOptions& options) {
  if (options.outerPoints < 8) throw Error("a slice's outer contour needs at least 8 points");
  if (!(options.noiseAreaMm2 >= 0.0) || !(options.smallAreaMm2 >= 0.0))
    throw Error("the noise and small-contour areas must be 0 mm² or more");
  if (options.gapMargin < 0) throw Error("the gap margin must be 0 or more rays");
  OuterContourResult result;
  OuterContourCounts& counts = result.counts;
  for (const ContourSlice& slice : set.slices) {
    ++counts.slices;
    counts.contours += static_cast<int>(slice.contours.size());
    LoopRemovalOptions loopOptions = options.loops;
    if (options.loopSearchCentre) {  // the ball's disc in this slice
      const double offset = slice.frame.normal().dot(*options.loopSearchCentre - slice.frame.origin);
      if (std::abs(offset) < options.loopSearchRadiusMm) {
        loopOptions.searchCentre = slice.frame.project(*options.loopSearchCentre);
        loopOptions.searchRadiusMm = std::sqrt(options.loopSearchRadiusMm * options.loopSearchRadiusMm - offset * offset);
      }
    }
    std::vector<Contour2d> cleaned;
    std::vector<std::vector<char>> bridges;
    std::vector<RemovedLoop> loops;
    for (const Contour2d& contour : slice.contours) {
      const double area = contour.size() < 3 ? 0.0 : signedArea(contour);
      if (std::abs(area) < options.noiseAreaMm2) {
        ++counts.noiseRemoved;
      } else if (options.removeLoops && area >= options.smallAreaMm2) {  // an outline round bone, not a hole's
        LoopRemoval removal = removeInternalLoops(contour, loopOptions);
        for (const RemovedLoop& loop : removal.removed) ++counts.loopsRemoved[static_cast<int>(loop.variant) - 1];
        loops.insert(loops.end(), removal.removed.begin(), removal.removed.end());
        cleaned.push_back(std::move(removal.contour));
        bridges.push_back(std::move(removal.bridged));
      } else {
        cleaned.push_back(contour);
        bridges.emplace_back(contour.size(), 0);
      }
    }
    std::vector<const Contour2d*> candidates;
    for (const Contour2d& contour : cleaned) candidates.push_back(&contour);
    const auto bridgesOf = [&](const Contour2d* contour) -> const std::vector<char>& {
      return bridges[static_cast<std::size_t>(contour - cleaned.data())];
    };
    std::vector<const Contour2d*> outer;
    for (const Contour2d* contour : candidates) {
      bool nested = false;
      for (const Contour2d* other : candidates)
        if (other != contour && contains(*other, contour->front())) nested = true;
      if (nested) ++counts.innerRemoved;
      else if (signedArea(*contour) < options.smallAreaMm2) ++counts.smallRemoved;
      else outer.push_back(contour);
    }
    if (outer.empty()) continue;
    counts.stitched += static_cast<int>(outer.size());
    const Eigen::Vector2d centre = areaCentroid(outer);
    std::vector<const std::vector<char>*> outerBridges;
    for (const Contour2d* contour : outer) outerBridges.push_back(&bridgesOf(contour));
    const std::vector<double> farthest = outermostCrossings(outer, outerBridges, centre, options.outerPoints);
    const auto rayAt = [&](long k) {
      return farthest[static_cast<std::size_t>(((k % options.outerPoints) + options.outerPoints) % options.outerPoints)];
    };
    OuterContour& kept = result.contours.emplace_back();
    kept.position = slice.position;
    kept.frame = slice.frame;
    kept.loops = std::move(loops);
    const std::vector<char> dropped = wallRaysBesideGaps(farthest, options);
    for (long k = 0; k < options.outerPoints; ++k) {
      if (std::isnan(rayAt(k))) ++kept.raysWithoutBone;
      if (dropped[static_cast<std::size_t>(k)]) continue;
      const double angle = 2.0 * std::numbers::pi * static_cast<double>(k) / options.outerPoints;
      kept.points.push_back(centre + rayAt(k) * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
    }
    for (long k = 0; k < options.outerPoints; ++k)
      if (!std::isnan(rayAt(k)) && !std::isnan(rayAt(k + 1))) {
        const double a0 = 2.0 * std::numbers::pi * static_cast<double>(k) / options.outerPoints;
        const double a1 = 2.0 * std::numbers::pi * static_cast<double>(k + 1) / options.outerPoints;
        const Eigen::Vector2d p0 = rayAt(k) * Eigen::Vector2d(std::cos(a0), std::sin(a0));
        const Eigen::Vector2d p1 = rayAt(k + 1) * Eigen::Vector2d(std::cos(a1), std::sin(a1));
        kept.largestStepMm = std::max(kept.largestStepMm, (p1 - p0).norm());
      }
    if (kept.points.size() < 8) result.contours.pop_back();  // a sliver of bone, no outline to spline
  }
  counts.outerContours = static_cast<int>(result.contours.size());
  return result;
}

}  // namespace calvaria
