#include "calvaria/planning/implant/solid_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "calvaria/planning/mesh/mesh_repair.hpp"
#include "calvaria/planning/mesh/surface_sampling.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"
#include "calvaria/planning/common/percentile.hpp"

namespace calvaria {
namespace {

std::vector<double> distancesTo(const Eigen::MatrixX3d& points, const SurfaceIndex& surface) {
  std::vector<double> distances(static_cast<std::size_t>(points.rows()));
  for (Eigen::Index i = 0; i < points.rows(); ++i) distances[static_cast<std::size_t>(i)] = surface.closestPoint(points.row(i).transpose())->distance;
  return distances;
}

// Inside-voxel flags on the grid, by the parity of crossings along x through each voxel row.
std::vector<bool> voxelise(const SurfaceIndex& solid, const Eigen::Vector3d& origin, const Eigen::Vector3i& size, double voxel) {
  std::vector<bool> inside(static_cast<std::size_t>(size.x()) * size.y() * size.z(), false);
  for (int z = 0; z < size.z(); ++z)
    for (int y = 0; y < size.y(); ++y) {
      const Eigen::Vector3d start = origin + Eigen::Vector3d(-1.0, (y + 0.5) * voxel, (z + 0.5) * voxel);
      const std::vector<SurfaceHit> hits = solid.allHits(start, Eigen::Vector3d::UnitX());
      for (std::size_t h = 0; h + 1 < hits.size(); h += 2) {
        const double from = hits[h].distance - 1.0, to = hits[h + 1].distance - 1.0;  // relative to the grid origin
        const int first = std::max(0, static_cast<int>(std::ceil(from / voxel - 0.5)));
        const int last = std::min(size.x() - 1, static_cast<int>(std::floor(to / voxel - 0.5)));
        for (int x = first; x <= last; ++x) inside[(static_cast<std::size_t>(z) * size.y() + y) * size.x() + x] = true;
      }
    }
  return inside;
}

}  // namespace

SurfaceDeviation surfaceDeviation(const TriMesh& a, const TriMesh& b, std::size_t samples) {
  const SurfaceIndex indexA(a), indexB(b);
  const std::vector<double> ab = distancesTo(sampleSurface(a, samples), indexB);
  const std::vector<double> ba = distancesTo(sampleSurface(b, samples), indexA);
  SurfaceDeviation deviation;
  double sum = 0.0, squares = 0.0;
  for (const auto* side : {&ab, &ba})
    for (double d : *side) {
      sum += d;
      squares += d * d;
      deviation.max = std::max(deviation.max, d);
    }
  const double n = static_cast<double>(ab.size() + ba.size());
  deviation.mean = n > 0 ? sum / n : 0.0;
  deviation.rms = n > 0 ? std::sqrt(squares / n) : 0.0;
  deviation.hd95 = std::max(detail::percentile(ab, 0.95), detail::percentile(ba, 0.95));
  return deviation;
}

double diceOfSolids(const TriMesh& a, const TriMesh& b, double voxel) {
  const BoundingBox boxA = boundingBox(a), boxB = boundingBox(b);
  const Eigen::Vector3d low = boxA.min.cwiseMin(boxB.min) - Eigen::Vector3d::Constant(voxel);
  const Eigen::Vector3d high = boxA.max.cwiseMax(boxB.max) + Eigen::Vector3d::Constant(voxel);
  const Eigen::Vector3i size = ((high - low) / voxel).array().ceil().cast<int>();
  const std::vector<bool> inA = voxelise(SurfaceIndex(a), low, size, voxel), inB = voxelise(SurfaceIndex(b), low, size, voxel);
  std::size_t both = 0, countA = 0, countB = 0;
  for (std::size_t i = 0; i < inA.size(); ++i) {
    countA += inA[i];
    countB += inB[i];
    both += inA[i] && inB[i];
  }
  return countA + countB > 0 ? 2.0 * static_cast<double>(both) / static_cast<double>(countA + countB) : 0.0;
}

TriMesh outerFacesAlong(const TriMesh& solid, const DefectPatch& patch, double spacing) {
  const SurfaceIndex index(solid);
  double reach = 0.0, top = -std::numeric_limits<double>::infinity();
  for (Eigen::Index v = 0; v < solid.V.rows(); ++v) {
    reach = std::max(reach, patch.flatten(solid.V.row(v).transpose()).norm());
    top = std::max(top, patch.height(solid.V.row(v).transpose()));
  }
  std::vector<bool> seen(static_cast<std::size_t>(solid.F.rows()), false);
  for (double x = -reach; x <= reach; x += spacing)
    for (double y = -reach; y <= reach; y += spacing)
      if (const auto hit = index.firstHit(patch.lift({x, y}, top + 1.0), -patch.axis))
        // A cut wall grazed at its top edge is not outer surface, however many rays touch it.
        if (hit->normal.dot(patch.axis) > 0.25) seen[static_cast<std::size_t>(hit->face)] = true;
  return keptFaces(solid, seen);
}

}  // namespace calvaria
