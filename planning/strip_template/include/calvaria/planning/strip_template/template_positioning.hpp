#pragma once
// Where a strip template goes on the skull: the ends of its strips' centre lines, where the surgeon
// marks the segment's border, and their straight-line (calliper) distances to named reference
// points, printed on the pattern so that the foil is placed as planned.

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "calvaria/planning/strip_template/strip_template.hpp"
#include "calvaria/planning/strip_template/template_unfolding.hpp"

namespace calvaria {

struct StripEnd {
  std::string id;  // "H.1" at the main curve's start, "H.2" at its end; "V1.1" below, "V1.2" above
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // on the bone, mm
  Eigen::Vector2d flat = Eigen::Vector2d::Zero();   // on the pattern, mm
};

struct NamedPoint {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

struct PositioningDistance {
  std::string end;        // a StripEnd's id
  std::string reference;  // a NamedPoint's name
  double distanceMm = 0.0;
};

// Two ends per strip, in the template's strip order.
std::vector<StripEnd> stripEnds(const StripTemplate& strips, const FlatPattern& pattern);

// Every end to every reference point, by reference point, then by end.
std::vector<PositioningDistance> positioningDistances(std::span<const StripEnd> ends, std::span<const NamedPoint> references);

}  // namespace calvaria
