#pragma once
// The plate benches' measure of fit: from points spread over one surface (the intact bone over the
// defect) to the nearest point of another (the plate's inside, which also covers the overlap, so
// the measure is one way).

#include <algorithm>
#include <optional>
#include <vector>

#include "calvaria/planning/mesh/surface_sampling.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"

namespace calvaria::bench {

struct OneWay {
  double mean = 0.0, p95 = 0.0, max = 0.0;
};

// From points spread over `from` to the nearest point of `to`.
inline OneWay oneWayDistance(const TriMesh& from, const TriMesh& to) {
  const SurfaceIndex target(to);
  const Eigen::MatrixX3d points = sampleSurface(from, 5000);
  std::vector<double> distances;
  for (Eigen::Index i = 0; i < points.rows(); ++i)
    if (const std::optional<SurfacePoint> nearest = target.closestPoint(points.row(i).transpose())) distances.push_back(nearest->distance);
  OneWay result;
  if (distances.empty()) return result;
  for (const double d : distances) result.mean += d / double(distances.size());
  std::sort(distances.begin(), distances.end());
  result.p95 = distances[std::size_t(0.95 * double(distances.size() - 1))];
  result.max = distances.back();
  return result;
}

}  // namespace calvaria::bench
