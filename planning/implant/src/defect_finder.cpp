#include "calvaria/planning/implant/defect_finder.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/mesh/surface_sampling.hpp"
#include "percentile.hpp"
#include "calvaria/planning/common/union_find.hpp"
#include "calvaria/planning/spatial/point_index.hpp"

namespace calvaria {
namespace {

// Groups points closer than `reach` to one another; the groups, largest first.
std::vector<std::vector<Eigen::Index>> clusters(const Eigen::MatrixX3d& points, double reach) {
  std::vector<std::vector<Eigen::Index>> groups;
  if (points.rows() == 0) return groups;
  const detail::PointIndex index(points);
  detail::UnionFind sets(static_cast<std::size_t>(points.rows()));
  for (Eigen::Index i = 0; i < points.rows(); ++i)
    for (Eigen::Index j : index.within(points.row(i).transpose(), reach)) sets.unite(static_cast<int>(i), static_cast<int>(j));
  std::map<int, std::vector<Eigen::Index>> byRoot;
  for (Eigen::Index i = 0; i < points.rows(); ++i) byRoot[sets.find(static_cast<int>(i))].push_back(i);
  for (auto& [root, members] : byRoot) groups.push_back(std::move(members));
  std::sort(groups.begin(), groups.end(), [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return groups;
}

Eigen::Vector3d meanOf(const Eigen::MatrixX3d& points, const std::vector<Eigen::Index>& members) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (Eigen::Index i : members) sum += points.row(i).transpose();
  return sum / static_cast<double>(members.size());
}

std::optional<FoundDefect> mirrorEvidence(const SurfaceIndex& skull, const Plane& plane, const DefectSearchOptions& options) {
  const TriMesh& mesh = skull.mesh();
  const Eigen::MatrixX3d samples = sampleSurface(mesh, options.samples);
  const double areaPerSample = surfaceArea(mesh) / static_cast<double>(samples.rows());
  Eigen::MatrixX3d mirrored(samples.rows(), 3);
  std::vector<bool> missing(static_cast<std::size_t>(samples.rows()));
  std::vector<Eigen::Index> missingRows;
  for (Eigen::Index i = 0; i < samples.rows(); ++i) {
    mirrored.row(i) = plane.reflect(samples.row(i).transpose()).transpose();
    missing[static_cast<std::size_t>(i)] = !skull.closestPoint(mirrored.row(i).transpose(), options.missingDistance).has_value();
    if (missing[static_cast<std::size_t>(i)]) missingRows.push_back(i);
  }
  Eigen::MatrixX3d missingPoints(static_cast<Eigen::Index>(missingRows.size()), 3);
  for (std::size_t k = 0; k < missingRows.size(); ++k) missingPoints.row(static_cast<Eigen::Index>(k)) = mirrored.row(missingRows[k]);
  const double spacing = std::sqrt(areaPerSample);
  const detail::PointIndex mirroredIndex(mirrored);

  // The core of a defect: missing points with (nearly) nothing but missing bone around them. The thin
  // bone that a segmentation loses here and there, and a skull's small asymmetries, are narrow and
  // drop out; they would otherwise join the defect and pull its centre away.
  std::vector<Eigen::Index> coreRows;
  for (Eigen::Index i : missingRows) {
    const std::vector<Eigen::Index> around = mirroredIndex.within(mirrored.row(i).transpose(), options.coreRadius);
    const auto missingAround = std::count_if(around.begin(), around.end(), [&](Eigen::Index j) { return missing[static_cast<std::size_t>(j)]; });
    if (static_cast<double>(missingAround) >= 0.9 * static_cast<double>(around.size())) coreRows.push_back(i);
  }
  missingPoints.resize(static_cast<Eigen::Index>(coreRows.size()), 3);
  for (std::size_t k = 0; k < coreRows.size(); ++k) missingPoints.row(static_cast<Eigen::Index>(k)) = mirrored.row(coreRows[k]);

  // Of the enclosed core clusters, the one with the widest disc of missing bone about its centre: a
  // craniectomy is a round hole through the bone; what the segmentation lost of thin bone is ragged.
  std::optional<FoundDefect> best;
  for (const auto& group : clusters(missingPoints, 2.0 * spacing)) {
    const double area = 0.5 * static_cast<double>(group.size()) * areaPerSample;  // both tables are missing
    if (area < options.minimumCoreArea) break;
    const Eigen::Vector3d centre = meanOf(missingPoints, group);
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    double radius = 0.0;
    for (Eigen::Index i : group) {
      const Eigen::Vector3d d = missingPoints.row(i).transpose() - centre;
      scatter += d * d.transpose();
      radius = std::max(radius, d.norm());
    }
    radius += options.coreRadius;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
    const Eigen::Vector3d normal = eigen.eigenvectors().col(0), across = eigen.eigenvectors().col(2);
    const Eigen::Vector3d other = normal.cross(across);
    // Enclosed: mirrored bone that the skull does have, on at least 10 of 12 sides of the hole.
    constexpr int kSides = 12;
    std::vector<bool> sideHasBone(kSides, false);
    for (Eigen::Index j : mirroredIndex.within(centre, radius + 15.0)) {
      const Eigen::Vector3d d = mirrored.row(j).transpose() - centre;
      if (missing[static_cast<std::size_t>(j)] || d.norm() < radius + 2.0) continue;
      const double angle = std::atan2(d.dot(other), d.dot(across)) + std::numbers::pi;
      sideHasBone[static_cast<std::size_t>(std::min(kSides - 1, static_cast<int>(angle / (2.0 * std::numbers::pi) * kSides)))] = true;
    }
    if (std::count(sideHasBone.begin(), sideHasBone.end(), true) < kSides - 2) continue;
    // The widest ball about the centre in which (nearly) all the mirrored bone is missing.
    double inscribed = 0.0;
    for (double r = 1.0; r <= radius; r += 1.0) {
      const std::vector<Eigen::Index> inside = mirroredIndex.within(centre, r);
      const auto gone = std::count_if(inside.begin(), inside.end(), [&](Eigen::Index j) { return missing[static_cast<std::size_t>(j)]; });
      if (static_cast<double>(gone) < 0.9 * static_cast<double>(inside.size())) break;
      inscribed = r;
    }
    if (inscribed < options.minimumInscribedRadius) continue;
    if (!best || inscribed > best->radius) best = FoundDefect{centre, inscribed, "mirror", area};
  }
  return best;
}

// Toward the skull base, whatever the pose: in the mid-sagittal plane, across the skull's longest
// (front-to-back) extent, on the side where most of the openings are (the foramen magnum, the
// orbits, the nose and what the scan left out of the base all open below the vault). Each opening
// has one vote, whatever its size: a 90 mm craniectomy lets more rays out than all the openings of
// the base together, and weighed by its rays it turned "down" up (the 45 mm bifrontal defect of
// bench/implant_accuracy, found as the foramen magnum). A tie goes to the side with more rays.
struct Opening {
  Eigen::Vector3d direction;  // unit, the mean of its rays from the skull's middle
  double solidAngle;          // sr
};
Eigen::Vector3d towardSkullBase(const TriMesh& mesh, const Plane& symmetryPlane, const std::vector<Opening>& openings) {
  const Eigen::Vector3d lateral = symmetryPlane.normal.normalized();
  const Eigen::RowVector3d mean = mesh.V.colwise().mean();
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    Eigen::Vector3d d = (mesh.V.row(v) - mean).transpose();
    d -= d.dot(lateral) * lateral;  // in the mid-sagittal plane
    scatter += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
  const Eigen::Vector3d frontToBack = eigen.eigenvectors().col(2);
  Eigen::Vector3d down = lateral.cross(frontToBack).normalized();
  int votes = 0;
  double rays = 0.0;
  for (const Opening& opening : openings) {
    votes += opening.direction.dot(down) >= 0.0 ? 1 : -1;
    rays += opening.solidAngle * opening.direction.dot(down);
  }
  return votes > 0 || (votes == 0 && rays >= 0.0) ? down : Eigen::Vector3d(-down);
}

std::optional<FoundDefect> openingEvidence(const SurfaceIndex& skull, const Plane& symmetryPlane, const DefectSearchOptions& options) {
  const BoundingBox box = boundingBox(skull.mesh());
  const Eigen::Vector3d origin = 0.5 * (box.min + box.max);
  const int n = options.rayDirections;
  std::vector<Eigen::Vector3d> openDirections;
  std::vector<double> hitDistances;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < n; ++k) {  // a Fibonacci sphere: directions spread evenly
    const double z = 1.0 - (2.0 * k + 1.0) / n, r = std::sqrt(1.0 - z * z);
    const Eigen::Vector3d d(r * std::cos(golden * k), r * std::sin(golden * k), z);
    if (const auto hit = skull.firstHit(origin, d))
      hitDistances.push_back(hit->distance);
    else
      openDirections.push_back(d);
  }
  if (openDirections.empty() || hitDistances.empty()) return std::nullopt;
  Eigen::MatrixX3d points(static_cast<Eigen::Index>(openDirections.size()), 3);
  for (std::size_t k = 0; k < openDirections.size(); ++k) points.row(static_cast<Eigen::Index>(k)) = openDirections[k];
  const double spacing = std::sqrt(4.0 * std::numbers::pi / n);
  const auto groups = clusters(points, 1.8 * spacing);
  const double reach = detail::median(hitDistances);
  // The head's own openings (the foramen magnum, the orbits, the nose, the skull base the scan left
  // out) lie toward the base; a defect is looked for among the openings of the vault, the largest
  // first. The boundary lies 17 degrees below the skull's equator, so that an occipital or temporal
  // defect low on the vault is still seen (the orbits and the nose lie 50 degrees and more below it).
  std::vector<Opening> openings;  // those big enough to be a defect, the largest first
  for (const auto& group : groups) {
    const Opening opening{meanOf(points, group).normalized(), static_cast<double>(group.size()) * 4.0 * std::numbers::pi / n};
    if (opening.solidAngle * reach * reach < options.minimumArea) break;
    openings.push_back(opening);
  }
  const Eigen::Vector3d down = towardSkullBase(skull.mesh(), symmetryPlane, openings);
  for (const auto& [direction, solidAngle] : openings) {
    if (direction.dot(down) > options.vaultBelowEquator) continue;
    // Only a defect that reaches the midline is left for this test to find: one to the side would
    // have shown in the mirror image, so an opening there is thin bone that the scan lost on both
    // sides (the temporal squama), or the ear.
    const Eigen::Vector3d centre = origin + reach * direction;
    const double radius = reach * std::sqrt(solidAngle / std::numbers::pi);
    if (std::abs(symmetryPlane.signedDistance(centre)) > radius + options.midlineReach) continue;
    return FoundDefect{centre, radius, "opening", solidAngle};
  }
  return std::nullopt;
}

}  // namespace

FoundDefect findDefect(const SurfaceIndex& skull, const Plane& symmetryPlane, const DefectSearchOptions& options) {
  if (auto found = mirrorEvidence(skull, symmetryPlane, options)) return *found;
  if (auto found = openingEvidence(skull, symmetryPlane, options)) return *found;
  throw Error(fmt::format("no defect found: the skull's mirror image has no bone it lacks (over {:.0f} mm²) and no opening "
                          "of the vault reaches its midline; give the defect centre with --defect-center X,Y,Z",
                          options.minimumArea));
}

}  // namespace calvaria
