#include "calvaria/planning/ct/internal_loops.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <unordered_map>
#include <utility>
#include <vector>

#include "calvaria/planning/common/error.hpp"

namespace calvaria {

namespace {

// Prefix sums and sparse tables over one contour, so that any arc's enclosed area and bounding box
// cost O(1): the pair search looks at many arcs.
class ArcMeasures {
 public:
  explicit ArcMeasures(const Contour2d& c) : c_(c), n_(static_cast<int>(c.size())) {
    cross_.assign(static_cast<std::size_t>(n_) + 1, 0.0);
    for (int k = 0; k < n_; ++k) cross_[static_cast<std::size_t>(k) + 1] = cross_[static_cast<std::size_t>(k)] + cross(k, (k + 1) % n_);
    int levels = 1;
    while ((1 << levels) <= n_) ++levels;
    for (int axis = 0; axis < 2; ++axis) {
      low_[axis].assign(static_cast<std::size_t>(levels), std::vector<double>(static_cast<std::size_t>(n_)));
      high_[axis] = low_[axis];
      for (int k = 0; k < n_; ++k) low_[axis][0][static_cast<std::size_t>(k)] = high_[axis][0][static_cast<std::size_t>(k)] = c[static_cast<std::size_t>(k)][axis];
      for (int l = 1; l < levels; ++l)
        for (int k = 0; k + (1 << l) <= n_; ++k) {
          const std::size_t a = static_cast<std::size_t>(k), b = static_cast<std::size_t>(k + (1 << (l - 1)));
          low_[axis][static_cast<std::size_t>(l)][a] = std::min(low_[axis][static_cast<std::size_t>(l - 1)][a], low_[axis][static_cast<std::size_t>(l - 1)][b]);
          high_[axis][static_cast<std::size_t>(l)][a] = std::max(high_[axis][static_cast<std::size_t>(l - 1)][a], high_[axis][static_cast<std::size_t>(l - 1)][b]);
        }
    }
  }

  // The arc from point `from` to point `to` going forward (wrapping), both included.
  int count(int from, int to) const { return ((to - from) % n_ + n_) % n_ + 1; }
  double area(int from, int to) const {  // between the arc and the chord back from `to` to `from`
    const double along = to >= from ? cross_[static_cast<std::size_t>(to)] - cross_[static_cast<std::size_t>(from)]
                                     : cross_[static_cast<std::size_t>(n_)] - cross_[static_cast<std::size_t>(from)] + cross_[static_cast<std::size_t>(to)];
    return 0.5 * (along + cross(to, from));
  }
  // Bounding box of the arc: {xmin, xmax, ymin, ymax}.
  std::array<double, 4> box(int from, int to) const {
    if (to >= from) return rangeBox(from, to);
    const std::array<double, 4> a = rangeBox(from, n_ - 1), b = rangeBox(0, to);
    return {std::min(a[0], b[0]), std::max(a[1], b[1]), std::min(a[2], b[2]), std::max(a[3], b[3])};
  }

 private:
  double cross(int a, int b) const {
    const Eigen::Vector2d& p = c_[static_cast<std::size_t>(a)];
    const Eigen::Vector2d& q = c_[static_cast<std::size_t>(b)];
    return p.x() * q.y() - q.x() * p.y();
  }
  std::array<double, 4> rangeBox(int from, int to) const {
    int l = 0;
    while ((2 << l) <= to - from + 1) ++l;
    const std::size_t a = static_cast<std::size_t>(from), b = static_cast<std::size_t>(to - (1 << l) + 1), L = static_cast<std::size_t>(l);
    return {std::min(low_[0][L][a], low_[0][L][b]), std::max(high_[0][L][a], high_[0][L][b]),
            std::min(low_[1][L][a], low_[1][L][b]), std::max(high_[1][L][a], high_[1][L][b])};
  }
  const Contour2d& c_;
  int n_;
  std::vector<double> cross_;
  std::vector<std::vector<double>> low_[2], high_[2];
};

struct Candidate {
  int from = -1, to = -1;  // the loop is the arc from → to, both kept as its start and end
  double area = 0.0;
};

// How many sides of the arc's bounding box lie on the contour's own (within the tolerance).
int sidesOnEnvelope(const std::array<double, 4>& arc, const std::array<double, 4>& whole, double tolerance) {
  int sides = 0;
  for (int s = 0; s < 4; ++s) sides += std::abs(arc[static_cast<std::size_t>(s)] - whole[static_cast<std::size_t>(s)]) <= tolerance;
  return sides;
}

// The arc between a and b (either way round) that is an internal loop of at least `least` points,
// if it encloses more than `best`.
void consider(const ArcMeasures& arcs, int a, int b, int least, int most, const std::array<double, 4>& envelope,
              double tolerance, double leastArea, Candidate& best) {
  for (const auto& [from, to] : {std::pair{a, b}, std::pair{b, a}}) {
    const int points = arcs.count(from, to) - 2;
    if (points < least || points > most) continue;
    if (sidesOnEnvelope(arcs.box(from, to), envelope, tolerance) > 1) continue;
    // The loop, traversed with the bone on its left and closed by the chord, runs clockwise round
    // the space it cuts off: a negative area.
    const double area = -arcs.area(from, to);
    if (area > best.area && area >= leastArea) best = {from, to, area};
  }
}

// The contour with the arc from → to replaced by its chord, with points at the contour's spacing
// along the chord where asked (variant 1 inserts them; variants 2 and 3 do not). The chord's segments
// are marked as bridges; the kept segments keep their marks.
void removeArc(LoopRemoval& removal, int from, int to, bool interpolate) {
  const Contour2d c = removal.contour;
  const std::vector<char> bridged = removal.bridged;
  const int n = static_cast<int>(c.size());
  removal.contour.clear();
  removal.bridged.clear();
  for (int k = to;; k = (k + 1) % n) {
    removal.contour.push_back(c[static_cast<std::size_t>(k)]);
    removal.bridged.push_back(k == from ? 1 : bridged[static_cast<std::size_t>(k)]);
    if (k == from) break;
  }
  if (interpolate) {
    const double spacing = perimeter(c) / n;
    const Eigen::Vector2d a = c[static_cast<std::size_t>(from)], b = c[static_cast<std::size_t>(to)];
    const int steps = static_cast<int>(std::floor((b - a).norm() / std::max(spacing, 1e-9)));
    for (int s = 1; s < steps; ++s) {
      removal.contour.push_back(a + (b - a) * (static_cast<double>(s) / steps));
      removal.bridged.push_back(1);
    }
  }
}

std::array<double, 4> envelopeOf(const Contour2d& c) {
  std::array<double, 4> box{c[0].x(), c[0].x(), c[0].y(), c[0].y()};
  for (const Eigen::Vector2d& p : c) box = {std::min(box[0], p.x()), std::max(box[1], p.x()), std::min(box[2], p.y()), std::max(box[3], p.y())};
  return box;
}

// Variant 1 and 3: pairs of points at most `distance` apart (through a grid of that cell size), each
// allowed by `allowed`.
template <class Allowed>
Candidate largestLoopOfPairs(const Contour2d& c, double distance, int least, const LoopRemovalOptions& options,
                             Allowed&& allowed) {
  const int n = static_cast<int>(c.size());
  const ArcMeasures arcs(c);
  const std::array<double, 4> envelope = envelopeOf(c);
  std::unordered_map<long long, std::vector<int>> grid;
  const auto cellOf = [&](const Eigen::Vector2d& p) {
    return std::pair<long long, long long>{static_cast<long long>(std::floor(p.x() / distance)), static_cast<long long>(std::floor(p.y() / distance))};
  };
  const auto key = [](long long x, long long y) { return x * 1000003LL + y; };
  for (int k = 0; k < n; ++k)
    if (allowed(k)) {
      const auto [x, y] = cellOf(c[static_cast<std::size_t>(k)]);
      grid[key(x, y)].push_back(k);
    }
  Candidate best;
  for (int a = 0; a < n; ++a) {
    if (!allowed(a)) continue;
    const auto [x, y] = cellOf(c[static_cast<std::size_t>(a)]);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy) {
        const auto cell = grid.find(key(x + dx, y + dy));
        if (cell == grid.end()) continue;
        for (const int b : cell->second)
          if (b > a && (c[static_cast<std::size_t>(a)] - c[static_cast<std::size_t>(b)]).norm() <= distance)
            consider(arcs, a, b, least, n, envelope, options.envelopeToleranceMm, options.leastAreaMm2, best);
      }
  }
  return best;
}

// The cumulative angle diagram (each segment's direction against the x axis, unwrapped along the
// contour): a closed outline turns steadily through 360°, its least-squares line spanning the diagram's
// range; a wide-open U turns back on itself, and the line's range is small against the diagram's.
bool looksWideOpen(const Contour2d& c, double lineRangeShare) {
  const std::size_t n = c.size();
  std::vector<double> angle(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d d = c[(k + 1) % n] - c[k];
    angle[k] = std::atan2(d.y(), d.x());
    if (k > 0) {
      while (angle[k] - angle[k - 1] > std::numbers::pi) angle[k] -= 2.0 * std::numbers::pi;
      while (angle[k] - angle[k - 1] < -std::numbers::pi) angle[k] += 2.0 * std::numbers::pi;
    }
  }
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double x = static_cast<double>(k);
    sx += x, sy += angle[k], sxx += x * x, sxy += x * angle[k];
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const double lineRange = std::abs(slope) * static_cast<double>(n - 1);
  const auto [low, high] = std::minmax_element(angle.begin(), angle.end());
  return lineRange < lineRangeShare * (*high - *low);
}

// Variant 2: the convex hull's edges bridge the contour's pockets; the pocket holding about half of
// the points, the largest, is the U's inside. No distance limit: the opening may be as wide as it is.
Candidate largestWideOpenLoop(const Contour2d& c, const LoopRemovalOptions& options) {
  const int n = static_cast<int>(c.size());
  // Andrew's monotone chain over indices, then the hull's vertices in contour order.
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) order[static_cast<std::size_t>(k)] = k;
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return c[static_cast<std::size_t>(a)].x() < c[static_cast<std::size_t>(b)].x() ||
           (c[static_cast<std::size_t>(a)].x() == c[static_cast<std::size_t>(b)].x() && c[static_cast<std::size_t>(a)].y() < c[static_cast<std::size_t>(b)].y());
  });
  const auto turn = [&](int o, int a, int b) {
    const Eigen::Vector2d u = c[static_cast<std::size_t>(a)] - c[static_cast<std::size_t>(o)], v = c[static_cast<std::size_t>(b)] - c[static_cast<std::size_t>(o)];
    return u.x() * v.y() - u.y() * v.x();
  };
  std::vector<int> hull;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t base = hull.size();
    for (const int k : order) {
      while (hull.size() >= base + 2 && turn(hull[hull.size() - 2], hull.back(), k) <= 0) hull.pop_back();
      hull.push_back(k);
    }
    hull.pop_back();
    std::reverse(order.begin(), order.end());
  }
  std::sort(hull.begin(), hull.end());
  const ArcMeasures arcs(c);
  const std::array<double, 4> envelope = envelopeOf(c);
  const int least = std::max(options.leastPoints, static_cast<int>(std::ceil((options.secondVariantShare - options.secondVariantSpread) * n)));
  const int most = static_cast<int>(std::floor((options.secondVariantShare + options.secondVariantSpread) * n));
  Candidate best;
  for (std::size_t h = 0; h < hull.size(); ++h) {
    const int from = hull[h], to = hull[(h + 1) % hull.size()];
    const Eigen::Vector2d a = c[static_cast<std::size_t>(from)], chord = c[static_cast<std::size_t>(to)] - a;
    double depth = 0.0;
    for (int k = from; k != to; k = (k + 1) % n) {
      const Eigen::Vector2d d = c[static_cast<std::size_t>(k)] - a;
      depth = std::max(depth, std::abs(chord.x() * d.y() - chord.y() * d.x()) / std::max(chord.norm(), 1e-12));
    }
    if (depth < options.secondVariantDepth * chord.norm()) continue;
    consider(arcs, from, to, least, most, envelope, options.envelopeToleranceMm, options.leastAreaMm2, best);
  }
  return best;
}

void record(LoopRemoval& removal, LoopVariant variant, const Candidate& loop, const Contour2d& before, bool interpolate) {
  removal.removed.push_back({variant, before[static_cast<std::size_t>(loop.from)], before[static_cast<std::size_t>(loop.to)],
                             static_cast<int>(((loop.to - loop.from) % static_cast<int>(before.size()) + static_cast<int>(before.size())) % static_cast<int>(before.size())) - 1,
                             loop.area});
  removeArc(removal, loop.from, loop.to, interpolate);
}

}  // namespace

LoopRemoval removeInternalLoops(const Contour2d& contour, const LoopRemovalOptions& options) {
  if (!(options.firstVariantDistanceMm > 0.0)) throw Error("the loops' start-end distance must be above 0 mm");
  LoopRemoval removal{contour, std::vector<char>(contour.size(), 0), {}};
  for (int iteration = 0; iteration < options.maximumIterations && removal.contour.size() >= 8; ++iteration) {
    const int least = std::max(options.leastPoints, static_cast<int>(std::ceil(options.firstVariantShare * static_cast<double>(removal.contour.size()))));
    const Candidate loop = largestLoopOfPairs(removal.contour, options.firstVariantDistanceMm, least, options, [](int) { return true; });
    if (loop.from < 0) break;
    record(removal, LoopVariant::Restricted, loop, Contour2d(removal.contour), true);
  }
  if (options.secondVariant && removal.contour.size() >= 8 && looksWideOpen(removal.contour, options.secondVariantLineRange)) {
    const Candidate loop = largestWideOpenLoop(removal.contour, options);
    if (loop.from >= 0) record(removal, LoopVariant::WideOpen, loop, Contour2d(removal.contour), false);
  }
  if (options.searchCentre && options.searchRadiusMm > 0.0 && removal.contour.size() >= 8) {
    const Contour2d before = removal.contour;
    const int least = std::max(options.leastPoints, static_cast<int>(std::ceil(options.thirdVariantShare * static_cast<double>(before.size()))));
    const auto inside = [&](int k) { return (before[static_cast<std::size_t>(k)] - *options.searchCentre).norm() <= options.searchRadiusMm; };
    const Candidate loop = largestLoopOfPairs(before, 2.0 * options.searchRadiusMm, least, options, inside);
    if (loop.from >= 0) record(removal, LoopVariant::SearchRegion, loop, before, false);
  }
  return removal;
}

}  // namespace calvaria
