#include "calvaria/planning/compare/surface_comparison.hpp"

#include <fmt/format.h>

#include <chrono>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/common/parallel_for.hpp"
#include "calvaria/planning/compare/surface_distance.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"

namespace calvaria {
namespace {

RigidMotion alignment(const Eigen::MatrixX3d& points, const DistanceTarget& b, const ComparisonOptions& options, SurfaceComparison& out) {
  if (options.alignment == AlignmentMethod::None) return {};
  RigidMotion start;
  if (options.alignment == AlignmentMethod::LandmarksThenIcp) start = alignLandmarks(options.landmarks);
  const IcpResult icp = alignByIcp(points, b, start, options.icp);
  out.alignmentRmsMm = icp.rmsMm;
  out.iterations = icp.iterations;
  if (options.alignment == AlignmentMethod::LandmarksThenIcp) out.landmarkRmsMm = landmarkRmsMm(options.landmarks, icp.motion);
  return icp.motion;
}

// Whether a point (in B's frame) is one the region asks to measure.
class RegionTest {
 public:
  explicit RegionTest(const ComparisonRegion& region) : region_(region) {
    if (region.mask) mask_.emplace(*region.mask);
    if (region.centre && !(region.radiusMm > 0.0)) throw Error("a region round a point needs a positive radius");
  }
  bool keeps(const Eigen::Vector3d& p) const {
    if (region_.centre && (p - *region_.centre).norm() > region_.radiusMm) return false;
    return !mask_ || mask_->contains(p);
  }

 private:
  const ComparisonRegion& region_;
  std::optional<SurfaceIndex> mask_;
};

}  // namespace

const char* alignmentMethodName(AlignmentMethod method) {
  switch (method) {
    case AlignmentMethod::None: return "none";
    case AlignmentMethod::Icp: return "icp";
    case AlignmentMethod::LandmarksThenIcp: return "landmarks+icp";
  }
  return "";
}

SurfaceComparison compareSurfaces(const TriMesh& a, const TriMesh& b, const ComparisonOptions& options) {
  if (a.V.rows() == 0) throw Error("A has no points");
  const auto start = std::chrono::steady_clock::now();
  const DistanceTarget target(b);
  const double indexSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  SurfaceComparison out = compareSurfaces(a, target, options);
  out.alignmentSeconds += indexSeconds;  // the index of B is counted with the alignment
  return out;
}

SurfaceComparison compareSurfaces(const TriMesh& a, const DistanceTarget& target, const ComparisonOptions& options) {
  if (a.V.rows() == 0) throw Error("A has no points");
  SurfaceComparison out;
  out.method = options.alignment;
  out.pointsOfA = static_cast<std::size_t>(a.V.rows());
  const std::vector<Eigen::Index> kept = thinOnGrid(a.V, options.thinningMm);
  out.pointsAfterThinning = kept.size();
  const Eigen::MatrixX3d thinned = rowsAt(a.V, kept);

  const auto seconds = [start = std::chrono::steady_clock::now()] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  out.motion = alignment(thinned, target, options, out);
  out.alignmentSeconds = seconds();

  // Every vertex of A is measured (the colour map shows them all); the statistics take the thinned.
  out.vertexSignedMm.resize(out.pointsOfA);
  std::vector<char> inRegion(out.pointsOfA, 1);
  const RegionTest region(options.region);
  detail::parallelFor(out.pointsOfA, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const Eigen::Vector3d p = out.motion.apply(a.V.row(static_cast<Eigen::Index>(i)).transpose());
      out.vertexSignedMm[i] = target.nearest(p).signedDistance;
      if (!options.region.empty()) inRegion[i] = region.keeps(p) ? 1 : 0;
    }
  });
  out.measuringSeconds = seconds() - out.alignmentSeconds;
  std::vector<Eigen::Index> measured;
  measured.reserve(kept.size());
  for (Eigen::Index index : kept)
    if (inRegion[static_cast<std::size_t>(index)]) measured.push_back(index);
  if (measured.empty()) throw Error(fmt::format("the region keeps none of A's {} points", kept.size()));
  out.points = rowsAt(a.V, measured);
  out.signedMm.resize(measured.size());
  for (std::size_t i = 0; i < measured.size(); ++i) out.signedMm[i] = out.vertexSignedMm[static_cast<std::size_t>(measured[i])];
  out.statistics = deviationStatistics(out.signedMm);
  out.histogram = deviationHistogram(out.signedMm);
  return out;
}

}  // namespace calvaria
