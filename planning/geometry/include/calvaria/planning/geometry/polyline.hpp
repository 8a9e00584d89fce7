#pragma once
// Open polylines on the bone measured by arc length: where a point falls along a curve, the point
// at a given length, the part between two lengths. The strip templates lay their curves out by
// these lengths, so that the flat pattern keeps them.

#include <Eigen/Core>
#include <span>
#include <vector>

#include "calvaria/planning/geometry/plane.hpp"

namespace calvaria {

using Polyline = std::vector<Eigen::Vector3d>;

double polylineLength(std::span<const Eigen::Vector3d> line);

// The arc length from the first point to each point (first 0, last the length).
std::vector<double> arcLengths(std::span<const Eigen::Vector3d> line);

// The arc length along `line` of the point on it nearest `p`. A point beyond an end is measured on
// along the end's segment, so that it can come out below 0 or above the length.
double arcPosition(std::span<const Eigen::Vector3d> line, const Eigen::Vector3d& p);

// The distance from `p` to the nearest point of `line`.
double distanceToPolyline(std::span<const Eigen::Vector3d> line, const Eigen::Vector3d& p);

// The point at arc length s, clamped to the ends.
Eigen::Vector3d pointAtArcLength(std::span<const Eigen::Vector3d> line, double s);

// The unit direction of the line at arc length s, averaged over the chord from s − window/2 to
// s + window/2 so that a faceted surface's kinks do not turn it.
Eigen::Vector3d directionAtArcLength(std::span<const Eigen::Vector3d> line, double s, double window);

// Each point's signed distance from `plane`: the heights levelCrossings finds levels of.
std::vector<double> heightsAbove(std::span<const Eigen::Vector3d> line, const Plane& plane);

// The arc lengths at which the signed function `height` of the points (linear along each
// segment) crosses `level`, in order along the line.
std::vector<double> levelCrossings(std::span<const Eigen::Vector3d> line, std::span<const double> height, double level);

}  // namespace calvaria
