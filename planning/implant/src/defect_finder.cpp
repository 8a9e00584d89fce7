#include "calvaria/planning/implant/defect_finder.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <memory>
#include <optional>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/mesh/surface_sampling.hpp"
#include "calvaria/planning/common/percentile.hpp"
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

// The skull's surface samples mirrored in the symmetry plane, and which of them the skull lacks.
struct MirrorTest {
  Eigen::MatrixX3d mirrored;
  std::vector<bool> missing;
  std::vector<Eigen::Index> coreRows;  // missing with (nearly) nothing but missing bone around them
  double areaPerSample = 0.0;
  std::unique_ptr<detail::PointIndex> index;

  // mm² of outer surface the skull lacks within `radius` of `centre` (both tables count half).
  double missingAreaNear(const Eigen::Vector3d& centre, double radius) const {
    const std::vector<Eigen::Index> near = index->within(centre, radius);
    const auto gone = std::count_if(near.begin(), near.end(), [&](Eigen::Index j) { return missing[static_cast<std::size_t>(j)]; });
    return 0.5 * static_cast<double>(gone) * areaPerSample;
  }
};

MirrorTest mirrorTest(const SurfaceIndex& skull, const Plane& plane, const DefectSearchOptions& options) {
  MirrorTest test;
  const TriMesh& mesh = skull.mesh();
  const Eigen::MatrixX3d samples = sampleSurface(mesh, options.samples);
  test.areaPerSample = surfaceArea(mesh) / static_cast<double>(samples.rows());
  test.mirrored.resize(samples.rows(), 3);
  test.missing.resize(static_cast<std::size_t>(samples.rows()));
  for (Eigen::Index i = 0; i < samples.rows(); ++i) {
    test.mirrored.row(i) = plane.reflect(samples.row(i).transpose()).transpose();
    test.missing[static_cast<std::size_t>(i)] = !skull.closestPoint(test.mirrored.row(i).transpose(), options.missingDistance).has_value();
  }
  test.index = std::make_unique<detail::PointIndex>(test.mirrored);
  // The core of a defect: missing points with (nearly) nothing but missing bone around them. The thin
  // bone that a segmentation loses here and there, and a skull's small asymmetries, are narrow and
  // drop out; they would otherwise join the defect and pull its centre away.
  for (Eigen::Index i = 0; i < samples.rows(); ++i) {
    if (!test.missing[static_cast<std::size_t>(i)]) continue;
    const std::vector<Eigen::Index> around = test.index->within(test.mirrored.row(i).transpose(), options.coreRadius);
    const auto missingAround = std::count_if(around.begin(), around.end(), [&](Eigen::Index j) { return test.missing[static_cast<std::size_t>(j)]; });
    if (static_cast<double>(missingAround) >= 0.9 * static_cast<double>(around.size())) test.coreRows.push_back(i);
  }
  return test;
}

// Mirror evidence: of the enclosed core clusters, those that hold a ball of missing bone: a
// craniectomy is a round hole through the bone; what the segmentation lost of thin bone is ragged.
// The ball is centred on the cluster's deepest point (farthest from bone the skull has), not its
// mean, which an oval or a ragged rim pulls aside.
std::vector<FoundDefect> mirrorCandidates(const MirrorTest& test, const DefectSearchOptions& options) {
  Eigen::MatrixX3d missingPoints(static_cast<Eigen::Index>(test.coreRows.size()), 3);
  for (std::size_t k = 0; k < test.coreRows.size(); ++k) missingPoints.row(static_cast<Eigen::Index>(k)) = test.mirrored.row(test.coreRows[k]);
  std::vector<Eigen::Index> presentRows;
  for (Eigen::Index i = 0; i < test.mirrored.rows(); ++i)
    if (!test.missing[static_cast<std::size_t>(i)]) presentRows.push_back(i);
  Eigen::MatrixX3d presentPoints(static_cast<Eigen::Index>(presentRows.size()), 3);
  for (std::size_t k = 0; k < presentRows.size(); ++k) presentPoints.row(static_cast<Eigen::Index>(k)) = test.mirrored.row(presentRows[k]);
  if (presentRows.empty()) return {};
  const detail::PointIndex presentIndex(presentPoints);
  const double spacing = std::sqrt(test.areaPerSample);

  std::vector<FoundDefect> found;
  for (const auto& group : clusters(missingPoints, 2.0 * spacing)) {
    const double area = 0.5 * static_cast<double>(group.size()) * test.areaPerSample;  // both tables are missing
    if (area < options.minimumCoreArea) break;
    Eigen::Index deepest = group.front();
    double depth = 0.0;
    for (Eigen::Index i : group) {
      const double d = std::sqrt(presentIndex.closest(missingPoints.row(i).transpose()).second);
      if (d > depth) depth = d, deepest = i;
    }
    const Eigen::Vector3d centre = missingPoints.row(deepest).transpose();
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    double radius = 0.0;
    const Eigen::Vector3d mean = meanOf(missingPoints, group);
    for (Eigen::Index i : group) {
      const Eigen::Vector3d d = missingPoints.row(i).transpose() - mean;
      scatter += d * d.transpose();
      radius = std::max(radius, (missingPoints.row(i).transpose() - centre).norm());
    }
    radius += options.coreRadius;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
    const Eigen::Vector3d normal = eigen.eigenvectors().col(0), across = eigen.eigenvectors().col(2);
    const Eigen::Vector3d other = normal.cross(across);
    // Enclosed: mirrored bone that the skull does have, on at least 10 of 12 sides of the hole.
    constexpr int kSides = 12;
    std::vector<bool> sideHasBone(kSides, false);
    for (Eigen::Index j : test.index->within(centre, radius + 15.0)) {
      const Eigen::Vector3d d = test.mirrored.row(j).transpose() - centre;
      if (test.missing[static_cast<std::size_t>(j)] || d.norm() < radius + 2.0) continue;
      const double angle = std::atan2(d.dot(other), d.dot(across)) + std::numbers::pi;
      sideHasBone[static_cast<std::size_t>(std::min(kSides - 1, static_cast<int>(angle / (2.0 * std::numbers::pi) * kSides)))] = true;
    }
    if (std::count(sideHasBone.begin(), sideHasBone.end(), true) < kSides - 2) continue;
    if (depth < options.minimumInscribedRadius) continue;
    found.push_back(FoundDefect{centre, depth, "mirror", area, area});
  }
  return found;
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

// The openings of the vault: directions from inside the cranium in which rays leave the head.
struct VaultOpening {
  Eigen::Vector3d centre;  // where the rays leave, at the distance of the bone around the opening
  double radius;           // mm, of a disc of the same solid angle there
  double solidAngle;       // sr
  double fromPlane;        // mm, the centre from the mid-sagittal plane
};

std::vector<VaultOpening> vaultOpenings(const SurfaceIndex& skull, const Plane& symmetryPlane, const DefectSearchOptions& options) {
  const BoundingBox box = boundingBox(skull.mesh());
  const Eigen::Vector3d origin = 0.5 * (box.min + box.max);
  const int n = options.rayDirections;
  std::vector<Eigen::Vector3d> openDirections, hitDirections;
  std::vector<double> hitDistances;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < n; ++k) {  // a Fibonacci sphere: directions spread evenly
    const double z = 1.0 - (2.0 * k + 1.0) / n, r = std::sqrt(1.0 - z * z);
    const Eigen::Vector3d d(r * std::cos(golden * k), r * std::sin(golden * k), z);
    if (const auto hit = skull.firstHit(origin, d)) {
      hitDistances.push_back(hit->distance);
      hitDirections.push_back(d);
    } else {
      openDirections.push_back(d);
    }
  }
  if (openDirections.empty() || hitDistances.empty()) return {};
  Eigen::MatrixX3d points(static_cast<Eigen::Index>(openDirections.size()), 3);
  for (std::size_t k = 0; k < openDirections.size(); ++k) points.row(static_cast<Eigen::Index>(k)) = openDirections[k];
  const double spacing = std::sqrt(4.0 * std::numbers::pi / n);
  const auto groups = clusters(points, 1.8 * spacing);
  const double reach = detail::median(hitDistances);
  std::vector<Opening> openings;  // those big enough to be a defect, the largest first
  for (const auto& group : groups) {
    const Opening opening{meanOf(points, group).normalized(), static_cast<double>(group.size()) * 4.0 * std::numbers::pi / n};
    if (opening.solidAngle * reach * reach < options.minimumArea) break;
    openings.push_back(opening);
  }
  // The head's own openings (the foramen magnum, the orbits, the nose, the skull base the scan left
  // out) lie toward the base; a defect is looked for among the openings of the vault. The boundary
  // lies 17 degrees below the skull's equator, so that an occipital or temporal defect low on the
  // vault is still seen (the orbits and the nose lie 50 degrees and more below it).
  const Eigen::Vector3d down = towardSkullBase(skull.mesh(), symmetryPlane, openings);
  std::vector<VaultOpening> vault;
  for (const auto& [direction, solidAngle] : openings) {
    if (direction.dot(down) > options.vaultBelowEquator) continue;
    // The bone around the opening: the rays that hit within a little more than its angular radius.
    const double angularRadius = std::sqrt(solidAngle / std::numbers::pi);
    std::vector<double> around;
    for (std::size_t k = 0; k < hitDirections.size(); ++k)
      if (std::acos(std::clamp(hitDirections[k].dot(direction), -1.0, 1.0)) < angularRadius + 4.0 * spacing) around.push_back(hitDistances[k]);
    const double distance = around.empty() ? reach : detail::median(around);
    const Eigen::Vector3d centre = origin + distance * direction;
    vault.push_back(VaultOpening{centre, distance * angularRadius, solidAngle, symmetryPlane.signedDistance(centre)});
  }
  return vault;
}

}  // namespace

std::vector<FoundDefect> findDefectCandidates(const SurfaceIndex& skull, const Plane& symmetryPlane, const DefectSearchOptions& options) {
  const MirrorTest mirror = mirrorTest(skull, symmetryPlane, options);
  std::vector<FoundDefect> candidates;
  // An opening of the vault is a defect when it reaches the midline (mirroring cannot see those), or
  // when the mirror image shows the bone it lacks: one to the side without it is thin bone the scan
  // lost on both sides (the temporal squama), or the ear. Its score: the area it lacks.
  for (const VaultOpening& opening : vaultOpenings(skull, symmetryPlane, options)) {
    const double area = std::numbers::pi * opening.radius * opening.radius;
    const double lacking = mirror.missingAreaNear(opening.centre, opening.radius + options.coreRadius);
    if (std::abs(opening.fromPlane) <= opening.radius + options.midlineReach)
      candidates.push_back(FoundDefect{opening.centre, opening.radius, "opening", opening.solidAngle, area});
    else if (opening.radius >= options.minimumOneSidedRadius && lacking >= options.mirrorSupport * area)
      candidates.push_back(FoundDefect{opening.centre, opening.radius, "opening and mirror", opening.solidAngle, std::min(area, lacking)});
  }
  // Bone the mirror image has and the skull lacks, where the rays from the middle did not leave
  // through it (a low temporal defect behind the skull base): unless an opening found it already.
  for (const FoundDefect& hole : mirrorCandidates(mirror, options)) {
    const bool seen = std::any_of(candidates.begin(), candidates.end(),
                                  [&](const FoundDefect& c) { return (c.centre - hole.centre).norm() < c.radius + hole.radius; });
    if (!seen) candidates.push_back(hole);
  }
  // A defect is a hole the rays leave by: openings first, each kind by the bone it lacks.
  auto isOpening = [](const FoundDefect& c) { return c.evidence != "mirror"; };
  std::stable_sort(candidates.begin(), candidates.end(), [&](const FoundDefect& a, const FoundDefect& b) {
    if (isOpening(a) != isOpening(b)) return isOpening(a);
    return a.score > b.score;
  });
  return candidates;
}

std::string describeCandidates(const std::vector<FoundDefect>& candidates) {
  std::string text;
  for (const FoundDefect& c : candidates)
    text += fmt::format("{}({:.1f}, {:.1f}, {:.1f}), about {:.0f} mm across, by {}", text.empty() ? "" : "; ", c.centre.x(), c.centre.y(),
                        c.centre.z(), 2.0 * c.radius, c.evidence);
  return text;
}

Error noDefectFound(const DefectSearchOptions& options) {
  return Error(fmt::format("no defect found: the skull's mirror image has no bone it lacks (over {:.0f} mm²) and no opening "
                           "of the vault reaches its midline; give the defect centre with --defect-center X,Y,Z",
                           options.minimumArea));
}

FoundDefect findDefect(const SurfaceIndex& skull, const Plane& symmetryPlane, const DefectSearchOptions& options) {
  const std::vector<FoundDefect> candidates = findDefectCandidates(skull, symmetryPlane, options);
  if (candidates.empty()) throw noDefectFound(options);
  return candidates.front();
}

}  // namespace calvaria
