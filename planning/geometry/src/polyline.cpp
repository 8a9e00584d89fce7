#include "calvaria/planning/geometry/polyline.hpp"

#include <algorithm>
#include <limits>

namespace calvaria {

double polylineLength(std::span<const Eigen::Vector3d> line) {
  double total = 0.0;
  for (std::size_t k = 1; k < line.size(); ++k) total += (line[k] - line[k - 1]).norm();
  return total;
}

std::vector<double> arcLengths(std::span<const Eigen::Vector3d> line) {
  std::vector<double> s(line.size(), 0.0);
  for (std::size_t k = 1; k < line.size(); ++k) s[k] = s[k - 1] + (line[k] - line[k - 1]).norm();
  return s;
}

namespace {

struct NearestOnLine {
  std::size_t segment = 0;  // the segment from point k to k + 1
  double t = 0.0;           // unclamped parameter along it
  double distance = std::numeric_limits<double>::infinity();
};

NearestOnLine nearestOnLine(std::span<const Eigen::Vector3d> line, const Eigen::Vector3d& p) {
  NearestOnLine best;
  if (line.size() == 1) best.distance = (p - line[0]).norm();
  for (std::size_t k = 0; k + 1 < line.size(); ++k) {
    const Eigen::Vector3d d = line[k + 1] - line[k];
    const double lengthSquared = d.squaredNorm();
    const double t = lengthSquared > 0.0 ? (p - line[k]).dot(d) / lengthSquared : 0.0;
    const double distance = (p - (line[k] + std::clamp(t, 0.0, 1.0) * d)).norm();
    if (distance < best.distance) best = {k, t, distance};
  }
  return best;
}

}  // namespace

double arcPosition(std::span<const Eigen::Vector3d> line, const Eigen::Vector3d& p) {
  if (line.size() < 2) return 0.0;
  const NearestOnLine nearest = nearestOnLine(line, p);
  const std::vector<double> s = arcLengths(line);
  const double segmentLength = s[nearest.segment + 1] - s[nearest.segment];
  // Only the end segments measure on past their ends.
  double t = nearest.t;
  if (nearest.segment > 0) t = std::max(t, 0.0);
  if (nearest.segment + 2 < line.size()) t = std::min(t, 1.0);
  return s[nearest.segment] + t * segmentLength;
}

double distanceToPolyline(std::span<const Eigen::Vector3d> line, const Eigen::Vector3d& p) {
  return line.empty() ? std::numeric_limits<double>::infinity() : nearestOnLine(line, p).distance;
}

Eigen::Vector3d pointAtArcLength(std::span<const Eigen::Vector3d> line, double s) {
  if (line.empty()) return Eigen::Vector3d::Zero();
  double walked = 0.0;
  for (std::size_t k = 1; k < line.size(); ++k) {
    const double length = (line[k] - line[k - 1]).norm();
    if (s <= walked + length) {
      const double t = length > 0.0 ? std::clamp((s - walked) / length, 0.0, 1.0) : 0.0;
      return line[k - 1] + t * (line[k] - line[k - 1]);
    }
    walked += length;
  }
  return line.back();
}

Eigen::Vector3d directionAtArcLength(std::span<const Eigen::Vector3d> line, double s, double window) {
  const double length = polylineLength(line);
  const double from = std::clamp(s - 0.5 * window, 0.0, length), to = std::clamp(s + 0.5 * window, 0.0, length);
  Eigen::Vector3d chord = pointAtArcLength(line, to) - pointAtArcLength(line, from);
  if (chord.norm() < 1e-9 && line.size() >= 2) chord = line.back() - line.front();
  return chord.normalized();
}

std::vector<double> heightsAbove(std::span<const Eigen::Vector3d> line, const Plane& plane) {
  std::vector<double> heights;
  heights.reserve(line.size());
  for (const Eigen::Vector3d& p : line) heights.push_back(plane.signedDistance(p));
  return heights;
}

std::vector<double> levelCrossings(std::span<const Eigen::Vector3d> line, std::span<const double> height, double level) {
  std::vector<double> crossings;
  const std::vector<double> s = arcLengths(line);
  for (std::size_t k = 0; k + 1 < line.size(); ++k) {
    const double a = height[k] - level, b = height[k + 1] - level;
    if ((a < 0.0) == (b < 0.0)) continue;
    crossings.push_back(s[k] + (a / (a - b)) * (s[k + 1] - s[k]));
  }
  return crossings;
}

}  // namespace calvaria
