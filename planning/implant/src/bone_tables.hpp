#pragma once
// Internal: where a ray going into the head crosses the outer and the inner table of the bone.

#include <optional>
#include <vector>

#include "calvaria/planning/spatial/surface_index.hpp"

namespace calvaria::detail {

struct BoneTables {
  std::optional<SurfaceHit> entry;  // the first face entered inside the depth window
  std::optional<SurfaceHit> outer;  // that entry, when it faces out of the head (a table, not a cut wall)
  std::optional<SurfaceHit> inner;  // the exit that closes the bone, when it faces into the head
};

// `hits` along a ray with direction -axis, nearest first. The bone entered first within
// [fromDistance, toDistance] is followed through cavities shorter than `cavityGap` (sinus, diploe)
// down to its last exit, at most `maxThickness` deeper. A face counts as a table when its normal is
// within 75° of the axis (outer) or of -axis (inner).
inline BoneTables boneTablesAlong(const std::vector<SurfaceHit>& hits, const Eigen::Vector3d& axis, double fromDistance,
                                  double toDistance, double maxThickness, double cavityGap = 4.0) {
  constexpr double kTableCosine = 0.25;  // 75°: stair-stepped segmentations tilt facets far from the true normal
  BoneTables tables;
  std::size_t i = 0;
  // Skip what lies above the window and exits (a ray starting inside bone).
  while (i < hits.size() && (hits[i].distance < fromDistance || hits[i].normal.dot(axis) <= 0.0)) ++i;
  if (i == hits.size() || hits[i].distance > toDistance) return tables;
  tables.entry = hits[i];
  if (hits[i].normal.dot(axis) > kTableCosine) tables.outer = hits[i];
  const double bottom = hits[i].distance + maxThickness;
  std::optional<SurfaceHit> lastExit;
  for (++i; i < hits.size() && hits[i].distance <= bottom; ++i) {
    const bool entering = hits[i].normal.dot(axis) > 0.0;
    if (!entering) {
      lastExit = hits[i];
    } else if (lastExit && hits[i].distance - lastExit->distance > cavityGap) {
      break;  // the next bone down is another structure, not this plate
    }
  }
  if (lastExit && lastExit->normal.dot(axis) < -kTableCosine) tables.inner = lastExit;
  return tables;
}

}  // namespace calvaria::detail
