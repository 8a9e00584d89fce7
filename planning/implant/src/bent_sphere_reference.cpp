#include "bent_sphere_reference.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <optional>

#include "bone_tables.hpp"
#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/geometry/thin_plate_spline.hpp"

namespace calvaria {
namespace {

constexpr double kRayStart = 80.0;  // mm above the patch plane where the height rays start

// Height above the patch plane where the ray down the axis through q meets the sphere's near side.
std::optional<double> sphereHeight(const SphereFit& sphere, const DefectPatch& patch, const Eigen::Vector2d& q) {
  const Eigen::Vector3d offset = patch.lift(q, 0.0) - sphere.centre;
  const double along = offset.dot(patch.axis);
  const double across = (offset - along * patch.axis).squaredNorm();
  if (across >= sphere.radius * sphere.radius) return std::nullopt;
  return std::sqrt(sphere.radius * sphere.radius - across) - along;
}

}  // namespace

SphereReference bentSphereReference(const SurfaceIndex& skull, const DefectPatch& patch, const DefectRegion& region,
                                  const BentSphereOptions& options) {
  SphereReference result = fitRingSphere(skull, region);
  const SphereFit& sphere = result.sphere;

  // The outer table's height on the ring's inner part, less the sphere's, on a polar grid of about 2 mm.
  std::vector<Eigen::Vector2d> points;
  std::vector<double> misfit;
  const double bendReach = region.radius + std::min(options.bendRingWidth, region.ringWidth);
  for (double rho = region.radius; rho <= bendReach + 1e-9; rho += 2.0) {
    const int count = static_cast<int>(std::ceil(2.0 * std::numbers::pi * rho / 2.0));
    for (int k = 0; k < count; ++k) {
      const double angle = 2.0 * std::numbers::pi * k / count;
      const Eigen::Vector2d q = rho * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      const auto expected = sphereHeight(sphere, patch, q);
      if (!expected) continue;
      const std::vector<SurfaceHit> hits = skull.allHits(patch.lift(q, kRayStart), -patch.axis, kRayStart + 400.0);
      const double distance = kRayStart - *expected;
      const detail::BoneTables tables = detail::boneTablesAlong(hits, patch.axis, distance - options.guideTolerance,
                                                                distance + options.guideTolerance, 15.0);
      if (!tables.outer) continue;  // a natural opening, or bone too far off to be this skull's vault
      points.push_back(q);
      misfit.push_back((kRayStart - tables.outer->distance) - *expected);
    }
  }
  if (points.size() < 50)
    throw Error(fmt::format("sphere template: only {} points of outer table found on the ring {:.0f}-{:.0f} mm around "
                            "({:.1f}, {:.1f}, {:.1f}); the defect is open to the edge of the skull",
                            points.size(), region.radius, bendReach, patch.centre.x(), patch.centre.y(), patch.centre.z()));
  const ThinPlateSpline bend(points, misfit, options.smoothing);
  result.bendAtCentre = bend(Eigen::Vector2d::Zero());

  // The height field over the disk out to the ring's edge: outer surface, and the inner one the bone's
  // thickness further in along the sphere's radius.
  const double reach = region.radius + region.ringWidth;
  const int half = static_cast<int>(std::ceil(reach / options.gridSpacing));
  const int side = 2 * half + 1;
  std::vector<int> index(static_cast<std::size_t>(side) * side, -1);
  std::vector<Eigen::Vector3d> vertices;
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i) {
      const Eigen::Vector2d q((i - half) * options.gridSpacing, (j - half) * options.gridSpacing);
      if (q.norm() > reach) continue;
      const auto height = sphereHeight(sphere, patch, q);
      if (!height) continue;
      index[static_cast<std::size_t>(j) * side + i] = static_cast<int>(vertices.size());
      vertices.push_back(patch.lift(q, *height + bend(q)));
    }
  std::vector<Eigen::Vector3i> faces;
  for (int j = 0; j + 1 < side; ++j)
    for (int i = 0; i + 1 < side; ++i) {
      const int a = index[static_cast<std::size_t>(j) * side + i], b = index[static_cast<std::size_t>(j) * side + i + 1];
      const int c = index[static_cast<std::size_t>(j + 1) * side + i + 1], d = index[static_cast<std::size_t>(j + 1) * side + i];
      if (a < 0 || b < 0 || c < 0 || d < 0) continue;
      faces.emplace_back(a, b, c);  // counter-clockwise in (u, v): facing along the axis, out of the head
      faces.emplace_back(a, c, d);
    }
  TriMesh& outer = result.mesh;
  outer.V.resize(static_cast<Eigen::Index>(vertices.size()), 3);
  for (std::size_t v = 0; v < vertices.size(); ++v) outer.V.row(static_cast<Eigen::Index>(v)) = vertices[v].transpose();
  outer.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f) outer.F.row(static_cast<Eigen::Index>(f)) = faces[f].transpose();
  if (result.boneThickness > 0.0) {
    TriMesh inner = outer;
    for (Eigen::Index v = 0; v < inner.V.rows(); ++v) {
      const Eigen::Vector3d p = inner.V.row(v).transpose();
      inner.V.row(v) = (p - result.boneThickness * (p - sphere.centre).normalized()).transpose();
    }
    inner.F.col(1).swap(inner.F.col(2));  // faces into the head
    appendMesh(outer, inner);
  }
  return result;
}

}  // namespace calvaria
