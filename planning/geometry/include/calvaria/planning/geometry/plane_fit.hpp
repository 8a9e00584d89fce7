#pragma once
// Cutting planes from points the surgeon indicates on the bone. Three points give the plane through
// them; a longer sequence gives, as the template paper draws its main cutting plane, the plane that
// passes nearest the points (least squares) while standing perpendicular to the bone surface: the
// points' mean surface normal lies in the plane.

#include <optional>
#include <span>

#include "calvaria/planning/geometry/plane.hpp"

namespace calvaria {

// The plane through a, b and c, normal (b − a) × (c − a); nullopt when they (nearly) lie on a line:
// the triangle's smallest height under 0.1 mm.
std::optional<Plane> planeThroughPoints(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);

struct PerpendicularPlaneFit {
  Plane plane;
  double rmsDistanceMm = 0.0;  // of the points from the plane
};

// The least-squares plane through `points` whose normal is perpendicular to the mean of `normals`
// (the bone's outward normals at the points). Needs at least two points, not all on one spot, and
// normals that do not cancel out; nullopt otherwise.
std::optional<PerpendicularPlaneFit> fitPerpendicularPlane(std::span<const Eigen::Vector3d> points,
                                                           std::span<const Eigen::Vector3d> normals);

}  // namespace calvaria
