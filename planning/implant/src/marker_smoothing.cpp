#include "calvaria/planning/implant/marker_smoothing.hpp"

#include <fmt/format.h>

#include <cmath>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/spatial/point_index.hpp"

namespace calvaria {
namespace {

void smoothSide(std::vector<ImplantMarker>& markers, MarkerSide side, const Eigen::Vector3d& axis,
                const MarkerSmoothingOptions& options) {
  std::vector<std::size_t> members;
  for (std::size_t i = 0; i < markers.size(); ++i)
    if (markers[i].side == side) members.push_back(i);
  if (members.empty()) return;
  Eigen::MatrixX3d positions(static_cast<Eigen::Index>(members.size()), 3);
  for (std::size_t k = 0; k < members.size(); ++k) positions.row(static_cast<Eigen::Index>(k)) = markers[members[k]].position;
  const detail::PointIndex index(positions);
  std::vector<std::vector<Eigen::Index>> neighbours(members.size());
  for (std::size_t k = 0; k < members.size(); ++k) {
    if (markers[members[k]].kind == MarkerKind::Edge) continue;  // immutable
    for (Eigen::Index j : index.within(positions.row(static_cast<Eigen::Index>(k)).transpose(), options.radius))
      if (j != static_cast<Eigen::Index>(k)) neighbours[k].push_back(j);
  }
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    Eigen::MatrixX3d next = positions;  // Jacobi: every marker moves from the same previous positions
    for (std::size_t k = 0; k < members.size(); ++k) {
      if (neighbours[k].empty()) continue;
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      double weight = 0.0;
      for (Eigen::Index j : neighbours[k]) {
        const double w = markers[members[static_cast<std::size_t>(j)]].kind == MarkerKind::Edge ? options.borderWeight : 1.0;
        sum += w * positions.row(j).transpose();
        weight += w;
      }
      if (weight > 0.0) {
        // The average of equation (1), taken along the marker's own ray: the marker keeps its place on
        // the patch, so the triangulation of the placed markers cannot fold over.
        const Eigen::Vector3d current = positions.row(static_cast<Eigen::Index>(k)).transpose();
        const Eigen::Vector3d average = sum / weight;
        next.row(static_cast<Eigen::Index>(k)) = (current + axis.dot(average - current) * axis).transpose();
      }
    }
    positions = next;
  }
  for (std::size_t k = 0; k < members.size(); ++k) markers[members[k]].position = positions.row(static_cast<Eigen::Index>(k));
}

}  // namespace

void checkSmoothingOptions(const MarkerSmoothingOptions& options) {
  if (!(options.radius > 0.0) || !std::isfinite(options.radius))
    throw Error(fmt::format("marker smoothing: the radius x must be a positive number of mm, not {}", options.radius));
  if (!(options.borderWeight >= 0.0) || !std::isfinite(options.borderWeight))
    throw Error(fmt::format("marker smoothing: the border weight y must not be negative, not {}", options.borderWeight));
  if (options.iterations < 0) throw Error(fmt::format("marker smoothing: iterations must not be negative, not {}", options.iterations));
}

std::vector<ImplantMarker> smoothMarkers(const std::vector<ImplantMarker>& markers, const Eigen::Vector3d& axis,
                                         const MarkerSmoothingOptions& options) {
  checkSmoothingOptions(options);
  std::vector<ImplantMarker> smoothed = markers;
  if (options.iterations == 0) return smoothed;
  smoothSide(smoothed, MarkerSide::Outside, axis.normalized(), options);
  smoothSide(smoothed, MarkerSide::Inside, axis.normalized(), options);
  return smoothed;
}

}  // namespace calvaria
