#include "calvaria/planning/cutting/cut_path.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>

#include "calvaria/planning/common/error.hpp"
#include "solid_parts.hpp"
#include "calvaria/planning/mesh/mesh_boolean.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "calvaria/planning/mesh/self_intersection.hpp"

namespace calvaria {
namespace {

// A turn sharper than this (between the path's directions before and after a point) cannot be
// mitred: the kerf's inner side would fold over itself.
constexpr double kSharpestTurnDegrees = 120.0;

// One place along the resampled path: on the surface, with the direction the saw goes in.
struct Station {
  Eigen::Vector3d point;
  Eigen::Vector3d normal;  // outward surface normal, smoothed along the path
  double arcLength = 0.0;
  double depth = 0.0;  // below the outer table, mm
};

std::string pointText(const Eigen::Vector3d& p) { return fmt::format("({:.1f}, {:.1f}, {:.1f})", p.x(), p.y(), p.z()); }

// The surface point nearest p, with the vertex normals interpolated there (smooth across faces).
Station onSurface(const SurfaceIndex& bone, const Eigen::MatrixX3d& vertexNormal, const Eigen::Vector3d& p) {
  const std::optional<SurfacePoint> nearest = bone.closestPoint(p);
  if (!nearest) throw Error("cut path: the bone mesh is empty");
  const TriMesh& mesh = bone.mesh();
  const Eigen::Vector3d a = mesh.V.row(mesh.F(nearest->face, 0));
  const Eigen::Vector3d b = mesh.V.row(mesh.F(nearest->face, 1));
  const Eigen::Vector3d c = mesh.V.row(mesh.F(nearest->face, 2));
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double area2 = n.squaredNorm();
  Eigen::Vector3d weights(1.0 / 3, 1.0 / 3, 1.0 / 3);
  if (area2 > 0.0) {
    weights.x() = (b - nearest->point).cross(c - nearest->point).dot(n) / area2;
    weights.y() = (c - nearest->point).cross(a - nearest->point).dot(n) / area2;
    weights.z() = 1.0 - weights.x() - weights.y();
  }
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) normal += weights[k] * vertexNormal.row(mesh.F(nearest->face, k)).transpose();
  if (normal.norm() < 1e-12) normal = n;
  return Station{nearest->point, normal.normalized()};
}

// The drawn points, checked, and the path resampled on the surface at about `spacing`.
std::vector<Station> resampleOnSurface(const SurfaceIndex& bone, const Eigen::MatrixX3d& vertexNormal, const CutPath& path,
                                       double spacing, double farthestOffBone) {
  if (path.points.size() < 2) throw Error("cut path: a path needs at least two points");
  if (path.closed && path.points.size() < 3) throw Error("cut path: a closed path needs at least three points");
  for (std::size_t k = 0; k < path.points.size(); ++k) {
    const Eigen::Vector3d& p = path.points[k];
    if (!p.allFinite()) throw Error(fmt::format("cut path: point {} has a non-finite coordinate", k + 1));
    const double off = (onSurface(bone, vertexNormal, p).point - p).norm();
    if (off > farthestOffBone)
      throw Error(fmt::format("cut path: point {} {} lies {:.1f} mm off the bone (at most {} mm)", k + 1, pointText(p), off,
                              farthestOffBone));
  }
  std::vector<Eigen::Vector3d> drawn = path.points;
  if (path.closed) drawn.push_back(drawn.front());
  std::vector<Station> stations;
  for (std::size_t k = 0; k + 1 < drawn.size(); ++k) {
    const Eigen::Vector3d from = drawn[k];
    const Eigen::Vector3d to = drawn[k + 1];
    const int steps = std::max(1, static_cast<int>(std::ceil((to - from).norm() / spacing)));
    for (int i = 0; i < steps; ++i) stations.push_back(onSurface(bone, vertexNormal, from + (to - from) * (double(i) / steps)));
  }
  if (!path.closed) stations.push_back(onSurface(bone, vertexNormal, drawn.back()));
  return stations;
}

// Drops stations that crowd the one before (samples of a chord over a hollow land on the same
// surface point; rounding draws points together): a step much shorter than the wall's height
// would let the blade's walls fold. Sets the arc lengths.
void dropCrowded(std::vector<Station>& stations, bool closed, double shortest) {
  std::vector<Station> kept;
  for (Station& s : stations)
    if (kept.empty() || (s.point - kept.back().point).norm() > shortest) kept.push_back(std::move(s));
  if (closed && kept.size() > 1 && (kept.back().point - kept.front().point).norm() <= shortest) kept.pop_back();
  if (kept.size() < (closed ? 3u : 2u)) throw Error("cut path: the path is shorter than its sampling step");
  kept.front().arcLength = 0.0;
  for (std::size_t k = 1; k < kept.size(); ++k) kept[k].arcLength = kept[k - 1].arcLength + (kept[k].point - kept[k - 1].point).norm();
  stations = std::move(kept);
}

// The saw's direction at each station: the surface normal averaged over a disc around it (a ring of
// points `radius` away, moved onto the surface), then along the path over `radius` each side, so
// that the blade neither wobbles nor rolls with every bump of the mesh.
void smoothNormals(std::vector<Station>& stations, bool closed, double radius, const SurfaceIndex& bone,
                   const Eigen::MatrixX3d& vertexNormal) {
  constexpr int kRing = 8;
  for (Station& s : stations) {
    const Eigen::Vector3d x = s.normal.unitOrthogonal();
    const Eigen::Vector3d y = s.normal.cross(x);
    Eigen::Vector3d sum = s.normal;
    for (int k = 0; k < kRing; ++k) {
      const double t = 2.0 * M_PI * k / kRing;
      sum += onSurface(bone, vertexNormal, s.point + radius * (std::cos(t) * x + std::sin(t) * y)).normal;
    }
    if (sum.norm() > 1e-12) s.normal = sum.normalized();
  }
  const auto n = static_cast<long>(stations.size());
  const double length = stations.back().arcLength + (closed ? (stations.front().point - stations.back().point).norm() : 0.0);
  std::vector<Eigen::Vector3d> smoothed(stations.size());
  for (long j = 0; j < n; ++j) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (long i = 0; i < n; ++i) {
      double along = std::abs(stations[static_cast<std::size_t>(i)].arcLength - stations[static_cast<std::size_t>(j)].arcLength);
      if (closed) along = std::min(along, length - along);
      if (along <= radius) sum += stations[static_cast<std::size_t>(i)].normal * (1.0 - along / (radius + 1e-9));
    }
    smoothed[static_cast<std::size_t>(j)] = sum.norm() > 1e-12 ? sum.normalized() : stations[static_cast<std::size_t>(j)].normal;
  }
  for (long j = 0; j < n; ++j) stations[static_cast<std::size_t>(j)].normal = smoothed[static_cast<std::size_t>(j)];
}

// How deep the saw goes at each station: through the bone under it (the first exit from the bone
// along the inward normal) and a little further, at most the deepest cut; then the deepest of the
// neighbours, so that the blade's floor does not leave bone standing where the thickness jumps.
void setDepths(std::vector<Station>& stations, bool closed, const SurfaceIndex& bone, const CutPathOptions& options) {
  std::vector<double> depth(stations.size());
  for (std::size_t j = 0; j < stations.size(); ++j) {
    const Station& s = stations[j];
    const Eigen::Vector3d start = s.point + options.aboveSurfaceMm * s.normal;
    const Eigen::Vector3d inward = -s.normal;
    depth[j] = options.deepestCutMm;
    bool entered = false;
    for (const SurfaceHit& hit : bone.allHits(start, inward, options.aboveSurfaceMm + options.deepestCutMm)) {
      const bool exits = hit.normal.dot(inward) > 0.0;
      if (!exits) entered = true;
      if (exits && (entered || hit.distance > options.aboveSurfaceMm - 0.5)) {
        depth[j] = std::min(options.deepestCutMm, hit.distance - options.aboveSurfaceMm + options.pastInnerTableMm);
        break;
      }
    }
    depth[j] = std::max(depth[j], options.pastInnerTableMm);
  }
  const auto n = static_cast<long>(stations.size());
  constexpr long kWindow = 3;
  for (long j = 0; j < n; ++j) {
    double deepest = 0.0;
    for (long i = j - kWindow; i <= j + kWindow; ++i) {
      long k = i;
      if (closed) k = ((i % n) + n) % n;
      else if (k < 0 || k >= n) continue;
      deepest = std::max(deepest, depth[static_cast<std::size_t>(k)]);
    }
    stations[static_cast<std::size_t>(j)].depth = deepest;
  }
}

// The angle, in degrees, by which the path turns at station j (0 at an open path's ends).
double turnAt(const std::vector<Station>& stations, bool closed, long j) {
  const auto n = static_cast<long>(stations.size());
  if (!closed && (j == 0 || j == n - 1)) return 0.0;
  const Eigen::Vector3d& before = stations[static_cast<std::size_t>((j + n - 1) % n)].point;
  const Eigen::Vector3d& here = stations[static_cast<std::size_t>(j)].point;
  const Eigen::Vector3d& after = stations[static_cast<std::size_t>((j + 1) % n)].point;
  const double c = (here - before).normalized().dot((after - here).normalized());
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI;
}

// Rounds the resampled path where it turns sharply (each such point and its neighbours moved
// halfway toward their neighbours' middle, back onto the surface, until no station turns by more
// than kRoundedTurnDegrees): a saw cannot follow a kink, the kerf's inner side would fold at one,
// and a chord projected over a hollow makes one. Smooth stretches are left where they were.
constexpr double kRoundedTurnDegrees = 20.0;
constexpr int kRoundingPasses = 40;

void roundKinks(std::vector<Station>& stations, bool closed, double spacing, const SurfaceIndex& bone,
                const Eigen::MatrixX3d& vertexNormal) {
  const auto n = static_cast<long>(stations.size());
  // No station moves more than half a step from where it was drawn: rounding must not shrink a
  // small loop (a burr hole) into a point.
  std::vector<Eigen::Vector3d> drawn;
  for (const Station& s : stations) drawn.push_back(s.point);
  const double farthest = 0.5 * spacing;
  for (int pass = 0; pass < kRoundingPasses; ++pass) {
    std::vector<bool> move(stations.size(), false);
    bool any = false;
    for (long j = 0; j < n; ++j)
      if (turnAt(stations, closed, j) > kRoundedTurnDegrees)
        for (long k = j - 1; k <= j + 1; ++k) {
          if (!closed && (k <= 0 || k >= n - 1)) continue;
          move[static_cast<std::size_t>((k + n) % n)] = any = true;
        }
    if (!any) return;
    std::vector<Station> rounded = stations;
    for (long j = 0; j < n; ++j) {
      if (!move[static_cast<std::size_t>(j)]) continue;
      const Eigen::Vector3d& before = stations[static_cast<std::size_t>((j + n - 1) % n)].point;
      const Eigen::Vector3d& after = stations[static_cast<std::size_t>((j + 1) % n)].point;
      const Eigen::Vector3d& here = stations[static_cast<std::size_t>(j)].point;
      Eigen::Vector3d moved = here + 0.5 * (0.5 * (before + after) - here);
      const Eigen::Vector3d& origin = drawn[static_cast<std::size_t>(j)];
      if ((moved - origin).norm() > farthest) moved = origin + farthest * (moved - origin).normalized();
      rounded[static_cast<std::size_t>(j)] = onSurface(bone, vertexNormal, moved);
    }
    stations = std::move(rounded);
  }
}

// The blade's cross-section at one station: a rectangle kerf wide (mitred at turns, so that the
// width stays the kerf's on both sides), from above the outer table to below the inner one.
struct CrossSection {
  Eigen::Vector3d tangent;  // the section's plane normal: the path's direction there
  Eigen::Vector3d along;    // outward, in the section's plane: the saw's direction, reversed
  std::array<Eigen::Vector3d, 4> corners;  // top left, top right, bottom right, bottom left
};

class Blade {
 public:
  Blade(const std::vector<Station>& stations, bool closed, double kerfMm, const CutPathOptions& options)
      : stations_(stations), closed_(closed), halfKerf_(0.5 * kerfMm), above_(options.aboveSurfaceMm) {
    const double cosSharpest = std::cos(0.5 * kSharpestTurnDegrees * M_PI / 180.0);
    for (long j = 0; j < count(); ++j) {
      const Station& s = at(j);
      const Eigen::Vector3d in = (j == 0 && !closed_) ? (at(1).point - s.point).normalized() : (s.point - at(j - 1).point).normalized();
      const Eigen::Vector3d out = (j == count() - 1 && !closed_) ? in : (at(j + 1).point - s.point).normalized();
      const double cosHalfTurn = (in + out).normalized().dot(in);
      if (!std::isfinite(cosHalfTurn) || cosHalfTurn < cosSharpest)
        throw Error(fmt::format("cut path: the path turns by more than {}° at {}; round the corner with more points",
                                kSharpestTurnDegrees, pointText(s.point)));
      in_.push_back(in);
      out_.push_back(out);
      directions_.push_back(s.normal);
    }
  }

  long count() const { return static_cast<long>(stations_.size()); }
  long spans() const { return closed_ ? count() : count() - 1; }

  CrossSection section(long j) const {
    const auto k = static_cast<std::size_t>(wrap(j));
    const Station& s = stations_[k];
    CrossSection c;
    c.along = directions_[k];
    // The section contains the saw's direction, so its plane is normal to the path's direction
    // across the saw (the path's rise and fall over the bumps of the bone does not tilt it).
    const Eigen::Vector3d in = (in_[k] - in_[k].dot(c.along) * c.along).normalized();
    const Eigen::Vector3d out = (out_[k] - out_[k].dot(c.along) * c.along).normalized();
    c.tangent = (in + out).normalized();
    const double mitre = 1.0 / std::max(c.tangent.dot(in), 0.5);
    const Eigen::Vector3d side = c.tangent.cross(c.along) * (halfKerf_ * mitre);
    const Eigen::Vector3d top = s.point + above_ * c.along;
    const Eigen::Vector3d bottom = s.point - s.depth * c.along;
    c.corners = {top + side, top - side, bottom - side, bottom + side};
    return c;
  }

  // Where the surface normal turns quickly along the path, the deep end of the blade swings faster
  // than the path moves and consecutive sections would cross. The saw's direction is smoothed there
  // until every section lies ahead of the one before it; false when that cannot be reached.
  bool unfold() {
    constexpr int kPasses = 300;
    for (int pass = 0; pass < kPasses; ++pass) {
      std::vector<long> folded;
      for (long j = 0; j < spans(); ++j)
        if (crosses(j)) folded.push_back(j);
      if (folded.empty()) return true;
      std::vector<Eigen::Vector3d> smoothed = directions_;
      // The smoothed stretch grows while folds remain, so that a sharp change of direction is
      // spread over as many stations as it needs.
      const long reach = 1 + pass / 10;
      for (long j : folded)
        for (long k = j - reach; k <= j + 1 + reach; ++k) {
          if (!closed_ && (k < 0 || k >= count())) continue;
          smoothed[static_cast<std::size_t>(wrap(k))] =
              (directionAt(k - 1) + 2.0 * directionAt(k) + directionAt(k + 1)).normalized();
        }
      directions_ = std::move(smoothed);
    }
    return false;
  }

  // The blade's surface. Each section is a ring: down the right wall, across the floor, up the left
  // wall, across the top. The walls have a point every kWallStepMm, so that where the saw's direction
  // rolls from one section to the next (as it must around a loop on a dome) each wall quad twists
  // by a few micrometres instead of folding over the floor of a deep, thin blade.
  TriMesh mesh() const {
    constexpr double kWallStepMm = 2.0;
    double tallest = 0.0;
    for (const Station& s : stations_) tallest = std::max(tallest, above_ + s.depth);
    const int steps = std::max(1, static_cast<int>(std::ceil(tallest / kWallStepMm)));
    const int ring = 2 * (steps + 1);
    // Ring positions: right wall i at i, left wall i at ring − 1 − i (i = 0 at the top).
    const auto right = [&](long j, int i) { return static_cast<int>(ring * wrap(j) + i); };
    const auto left = [&](long j, int i) { return static_cast<int>(ring * wrap(j) + ring - 1 - i); };
    TriMesh blade;
    blade.V.resize(ring * count(), 3);
    for (long j = 0; j < count(); ++j) {
      const CrossSection c = section(j);
      for (int i = 0; i <= steps; ++i) {
        const double t = double(i) / steps;
        blade.V.row(right(j, i)) = (1.0 - t) * c.corners[1] + t * c.corners[2];
        blade.V.row(left(j, i)) = (1.0 - t) * c.corners[0] + t * c.corners[3];
      }
    }
    std::vector<std::array<int, 3>> faces;
    for (long j = 0; j < spans(); ++j) {
      const int here = static_cast<int>(ring * j);
      const int next = static_cast<int>(ring * wrap(j + 1));
      for (int k = 0; k < ring; ++k) {
        const int a = here + k, b = here + (k + 1) % ring, c = next + (k + 1) % ring, d = next + k;
        faces.push_back({a, b, c});
        faces.push_back({a, c, d});
      }
    }
    if (!closed_) {
      // The ends: strips of quads across the blade, from the top down.
      const long last = count() - 1;
      for (int i = 0; i < steps; ++i) {
        faces.push_back({right(0, i), left(0, i), left(0, i + 1)});
        faces.push_back({right(0, i), left(0, i + 1), right(0, i + 1)});
        faces.push_back({right(last, i), left(last, i + 1), left(last, i)});
        faces.push_back({right(last, i), right(last, i + 1), left(last, i + 1)});
      }
    }
    blade.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
    for (std::size_t f = 0; f < faces.size(); ++f)
      for (int k = 0; k < 3; ++k) blade.F(static_cast<Eigen::Index>(f), k) = faces[f][static_cast<std::size_t>(k)];
    if (signedVolume(blade) < 0.0) blade.F.col(1).swap(blade.F.col(2));
    return blade;
  }

 private:
  long wrap(long j) const { return closed_ ? ((j % count()) + count()) % count() : std::clamp(j, 0L, count() - 1); }
  const Station& at(long j) const { return stations_[static_cast<std::size_t>(wrap(j))]; }
  const Eigen::Vector3d& directionAt(long j) const { return directions_[static_cast<std::size_t>(wrap(j))]; }

  // Whether the sections at j and j + 1 (nearly) cross: a corner of either less than a third of the
  // path's step ahead of (or behind) the other's plane. Sections that close make the walls so
  // oblique that a wall's triangle cuts through the floor's.
  bool crosses(long j) const {
    const CrossSection a = section(j), b = section(j + 1);
    if (!a.tangent.allFinite() || !b.tangent.allFinite()) return true;  // the path runs along the saw there
    const Eigen::Vector3d& pa = at(j).point;
    const Eigen::Vector3d& pb = at(j + 1).point;
    const double least = 0.05 * (pb - pa).norm();
    for (const Eigen::Vector3d& corner : b.corners)
      if ((corner - pa).dot(a.tangent) < least) return true;
    for (const Eigen::Vector3d& corner : a.corners)
      if ((corner - pb).dot(b.tangent) > -least) return true;
    return false;
  }

  const std::vector<Station>& stations_;
  bool closed_;
  double halfKerf_, above_;
  std::vector<Eigen::Vector3d> in_, out_;  // the path's unit directions into and out of each station
  std::vector<Eigen::Vector3d> directions_;  // the saw's, reversed: outward, unit
};

}  // namespace

TriMesh sawKerfAlongPath(const SurfaceIndex& bone, const CutPath& path, double kerfMm, const CutPathOptions& options) {
  if (!std::isfinite(kerfMm) || kerfMm < kNarrowestPathKerfMm)
    throw Error(fmt::format("cut path: the kerf must be at least {} mm along a path, not {}", kNarrowestPathKerfMm, kerfMm));
  if (!(options.spacingMm > 0.0) || !(options.aboveSurfaceMm > 0.0) || !(options.pastInnerTableMm >= 0.0) ||
      !(options.deepestCutMm > 0.0) || !(options.normalSmoothingMm >= 0.0))
    throw Error("cut path: the spacing, the heights above and below the bone and the smoothing must be positive");
  const Eigen::MatrixX3d vertexNormal = vertexNormals(bone.mesh());
  const double spacing = std::max(options.spacingMm, kerfMm);
  std::vector<Station> stations = resampleOnSurface(bone, vertexNormal, path, spacing, options.farthestOffBoneMm);
  dropCrowded(stations, path.closed, 0.25 * spacing);
  roundKinks(stations, path.closed, spacing, bone, vertexNormal);
  dropCrowded(stations, path.closed, 0.5 * spacing);
  // Where the bone curves tightly under the path (an orbital rim, a ridge), the normal swings too
  // fast for a straight blade: the saw's direction is then averaged over a wider stretch, as a
  // surgeon holds the saw steady across such a place.
  constexpr int kWiderSmoothings = 3;
  const std::vector<Station> drawn = stations;
  for (int attempt = 0; attempt < kWiderSmoothings; ++attempt) {
    stations = drawn;
    smoothNormals(stations, path.closed, options.normalSmoothingMm * double(1 << attempt), bone, vertexNormal);
    setDepths(stations, path.closed, bone, options);
    Blade blade(stations, path.closed, kerfMm, options);
    if (!blade.unfold()) continue;
    TriMesh solid = blade.mesh();
    if (selfIntersectingFacePairs(solid) == 0) return solid;
  }
  throw Error(fmt::format("cut path: the saw's path crosses itself, or bends more tightly than its {} mm deep blade allows",
                          options.deepestCutMm));
}

PieceCut cutPieceByKerf(const TriMesh& piece, const TriMesh& kerf) {
  PieceCut cut;
  const BoundingBox a = boundingBox(piece);
  const BoundingBox b = boundingBox(kerf);
  if ((a.min.array() > b.max.array()).any() || (b.min.array() > a.max.array()).any()) {
    cut.parts.push_back(piece);
    return cut;
  }
  // The exact boolean refuses a result that would touch itself (the blade grazing an edge of the
  // bone exactly); a blade moved by a fraction of a micrometre misses that coincidence.
  constexpr int kTries = 4;
  for (int attempt = 0;; ++attempt) {
    try {
      TriMesh moved = kerf;
      if (attempt > 0) moved.V.rowwise() += Eigen::RowVector3d(1.0, 0.7, 0.3).normalized() * (2e-4 * attempt);
      const TriMesh rest = meshDifference(piece, moved);
      cut.kerfVolume = signedVolume(piece) - signedVolume(rest);
      cut.parts = solidParts(rest);
      return cut;
    } catch (const Error& error) {
      if (attempt + 1 == kTries) throw Error(fmt::format("cut path: the kerf could not be taken out of the bone ({})", error.what()));
    }
  }
}

}  // namespace calvaria
