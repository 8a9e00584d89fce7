#include "calvaria/interaction/gizmo_handle.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "calvaria/interaction/render_interop.hpp"

namespace calvaria::interaction {
namespace {

// The ray parameter and the distance at which the ray passes nearest the segment [a, b].
struct Passing {
  double along = 0.0, distance = 0.0;
};

Passing passSegment(const Eigen::Vector3d& origin, const Eigen::Vector3d& d, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d u = b - a, w = origin - a;
  const double uu = u.dot(u), ud = u.dot(d), uw = u.dot(w), dw = d.dot(w);
  const double denominator = uu - ud * ud;  // d is unit length
  double s = denominator > 1e-12 ? (uw - ud * dw) / denominator : 0.0;  // along the segment, 0..1 of u
  s = std::clamp(s, 0.0, 1.0);
  const Eigen::Vector3d onSegment = a + s * u;
  const double t = std::max(0.0, (onSegment - origin).dot(d));
  return {t, (origin + t * d - onSegment).norm()};
}

}  // namespace

std::optional<GizmoHandle> gizmoHandleUnderRay(const render::Gizmo& gizmo, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
  const Eigen::Vector3d d = direction.normalized(), centre = interaction::toEigen(gizmo.origin);
  const double size = gizmo.size, tolerance = kGizmoHandleTolerance * size;
  // The arrows are small targets inside the rings: one within reach wins over any ring. An arrow
  // seen end-on, or a ring seen edge-on, cannot be dragged by a ray, so neither is offered.
  std::optional<GizmoHandle> arrow, ring;
  double arrowAlong = std::numeric_limits<double>::infinity(), ringAlong = arrowAlong;
  const auto offer = [](const Passing& passing, double within, GizmoHandle handle, std::optional<GizmoHandle>& best, double& bestAlong) {
    if (passing.distance <= within && passing.along < bestAlong) bestAlong = passing.along, best = handle;
  };
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d axis = interaction::toEigen(gizmo.axes[k]).normalized();
    const double facing = std::abs(axis.dot(d));
    if (facing < 0.97) {
      // From a little off the centre (where all three meet) to the tip, whose ball is larger.
      const Eigen::Vector3d tip = centre + size * axis;
      offer(passSegment(origin, d, centre + 0.15 * size * axis, tip), tolerance, {MoveMode::Translate, k}, arrow, arrowAlong);
      offer(passSegment(origin, d, tip, tip), 1.5 * tolerance, {MoveMode::Translate, k}, arrow, arrowAlong);
    }
    if (!gizmo.rotate || (gizmo.ringMask & (1u << k)) == 0 || facing < 0.15) continue;
    // The ring as short chords: 96 of them stay within 0.06 % of the radius of the circle.
    const Eigen::Vector3d u = axis.unitOrthogonal(), v = axis.cross(u);
    constexpr int kChords = 96;
    const double radius = render::kGizmoRingShare * size;
    Eigen::Vector3d previous = centre + radius * u;
    for (int s = 1; s <= kChords; ++s) {
      const double a = 2.0 * EIGEN_PI * s / kChords;
      const Eigen::Vector3d next = centre + radius * (std::cos(a) * u + std::sin(a) * v);
      offer(passSegment(origin, d, previous, next), tolerance, {MoveMode::Rotate, k}, ring, ringAlong);
      previous = next;
    }
  }
  return arrow ? arrow : ring;
}

std::optional<double> distanceAlongAxis(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, const Eigen::Vector3d& pivot,
                                        const Eigen::Vector3d& axis) {
  // The point of the axis line nearest the ray's line.
  const Eigen::Vector3d d = direction.normalized(), w = pivot - origin;
  const double b = axis.dot(d), denominator = 1.0 - b * b;
  if (denominator < 1e-6) return std::nullopt;  // looking along the axis: no way to tell
  return (b * d.dot(w) - axis.dot(w)) / denominator;
}

std::optional<double> angleAboutAxis(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, const Eigen::Vector3d& pivot,
                                     const Eigen::Vector3d& axis, const Eigen::Vector3d& zeroDirection) {
  const Eigen::Vector3d d = direction.normalized(), w = pivot - origin;
  const double facing = axis.dot(d);
  if (std::abs(facing) < 1e-6) return std::nullopt;  // the ray runs in that plane
  const Eigen::Vector3d onPlane = origin + (axis.dot(w) / facing) * d - pivot;
  const Eigen::Vector3d quarter = axis.cross(zeroDirection);
  return std::atan2(onPlane.dot(quarter), onPlane.dot(zeroDirection)) * 180.0 / EIGEN_PI;
}

double snapped(double value, double step, bool free) { return free || step <= 0.0 ? value : std::round(value / step) * step; }

double gizmoSizeFor(const render::CameraView& camera, const Eigen::Vector3d& point, double shareOfHeight) {
  // Perspective: projection[1][1] = 1 / tan(half the field of view), and w is the depth;
  // orthographic: projection[1][1] = 2 / height, and w is 1.
  const glm::vec4 eye = camera.view * glm::vec4(interaction::toGlm(point), 1.0f);
  const bool perspective = camera.projection[3][3] == 0.0f;
  const double depth = perspective ? std::max(1.0, double(-eye.z)) : 1.0;
  const double heightMm = 2.0 * depth / std::abs(double(camera.projection[1][1]));
  return shareOfHeight * heightMm;
}

}  // namespace calvaria::interaction
