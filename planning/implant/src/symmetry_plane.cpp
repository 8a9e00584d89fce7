#include "calvaria/planning/implant/symmetry_plane.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <future>
#include <numeric>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/mesh/surface_sampling.hpp"
#include "calvaria/planning/spatial/point_index.hpp"
#include "point_to_plane.hpp"

namespace calvaria {
namespace {

// Faces whose centroid lies in the excluded region (a known defect) take no part.
std::vector<bool> excludedFaces(const TriMesh& skull, const SymmetryPlaneOptions& options) {
  std::vector<bool> excluded(static_cast<std::size_t>(skull.F.rows()), false);
  if (!options.excludeCentre) return excluded;
  for (Eigen::Index f = 0; f < skull.F.rows(); ++f) {
    excluded[static_cast<std::size_t>(f)] = (faceCentroid(skull, f) - *options.excludeCentre).norm() < options.excludeRadius;
  }
  return excluded;
}

// The plane of an improper rigid motion x -> A x + t that is close to a reflection: its normal is the
// eigenvector of A's symmetric part closest to eigenvalue -1, its offset half the translation along it.
Plane planeOfReflection(const Eigen::Matrix3d& A, const Eigen::Vector3d& t, const Eigen::Vector3d& previousNormal) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(0.5 * (A + A.transpose()));
  Eigen::Vector3d normal = eigen.eigenvectors().col(0);  // eigenvalues ascending: the first is nearest -1
  if (normal.dot(previousNormal) < 0.0) normal = -normal;
  Plane plane;
  plane.normal = normal;
  plane.point = 0.5 * normal.dot(t) * normal;
  return plane;
}

SymmetryPlaneResult runMirrorIcp(const Eigen::MatrixX3d& samples, const detail::PointIndex& index,
                                 const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3d& targetNormals, Plane plane,
                                 const SymmetryPlaneOptions& options) {
  SymmetryPlaneResult result;
  for (int iteration = 0; iteration < options.maxIterations; ++iteration) {
    result.iterations = iteration + 1;
    Eigen::MatrixX3d mirrored(samples.rows(), 3);
    for (Eigen::Index i = 0; i < samples.rows(); ++i) mirrored.row(i) = plane.reflect(samples.row(i).transpose()).transpose();
    // Rigid: mirrored samples -> the skull's tangent planes.
    const detail::TrimmedStep step =
        detail::trimmedPointToPlaneStep(mirrored, index, vertices, targetNormals, options.inlierFraction);
    result.rmsDistance = step.rms;
    const Eigen::Matrix3d& R = step.rotation;
    const Eigen::Vector3d& shift = step.translation;
    const Eigen::Matrix3d A = R * plane.reflectionLinear();
    const Eigen::Vector3d t = R * plane.reflectionTranslation() + shift;
    const Plane next = planeOfReflection(A, t, plane.normal);
    const double turned = std::acos(std::clamp(next.normal.dot(plane.normal), -1.0, 1.0));
    const double moved = std::abs(plane.signedDistance(next.point));
    plane = next;
    if (turned < 2e-5 && moved < 5e-3) break;  // a few µm anywhere on the skull; trimming can make it cycle below that
  }
  result.plane = plane;
  return result;
}

// Every n-th sample: the samples are spread by area in face order, so this is an evenly spread subset.
Eigen::MatrixX3d everyNth(const Eigen::MatrixX3d& points, Eigen::Index n) {
  Eigen::MatrixX3d subset(std::max<Eigen::Index>(points.rows() / n, 1), 3);
  for (Eigen::Index i = 0; i < subset.rows(); ++i) subset.row(i) = points.row(std::min(n * i, points.rows() - 1));
  return subset;
}

}  // namespace

SymmetryPlaneResult estimateSymmetryPlane(const TriMesh& skull, const SymmetryPlaneOptions& options) {
  if (skull.V.rows() < 10) throw Error("symmetry plane: the skull mesh has too few vertices");
  // Both sides are spread evenly by area: a densely meshed cut face must not outweigh the vault.
  const std::vector<bool> excluded = excludedFaces(skull, options);
  const Eigen::MatrixX3d samples = sampleSurface(skull, options.samples, &excluded);
  if (samples.rows() < 10) throw Error("symmetry plane: the excluded region leaves too little bone to compare");
  std::vector<int> targetFaces;
  const Eigen::MatrixX3d targets = sampleSurface(skull, 4 * options.samples, nullptr, &targetFaces);
  const Eigen::MatrixX3d faceNormal = faceNormals(skull);
  Eigen::MatrixX3d targetNormals(targets.rows(), 3);
  for (Eigen::Index i = 0; i < targets.rows(); ++i) targetNormals.row(i) = faceNormal.row(targetFaces[static_cast<std::size_t>(i)]);
  const detail::PointIndex index(targets);

  // Coarse to fine: the plane settles on a quarter of the samples, and a few steps on all of them
  // only polish it, which costs a fraction of converging on all of them.
  const auto refine = [&](const Plane& start) {
    SymmetryPlaneResult settled = runMirrorIcp(everyNth(samples, 4), index, targets, targetNormals, start, options);
    SymmetryPlaneOptions polish = options;
    polish.maxIterations = std::min(options.maxIterations, 4);
    SymmetryPlaneResult result = runMirrorIcp(samples, index, targets, targetNormals, settled.plane, polish);
    result.iterations += settled.iterations;
    return result;
  };
  if (options.initial) return refine(*options.initial);

  // Mirror ICP only converges from within about 20° of the answer. A defect tilts the principal axes
  // of a skull whose width and height are alike by more than that, so the search starts from the
  // principal axes and 13 evenly spread directions, each run for twelve steps on a twentieth of the
  // samples (in parallel), and the best is refined. (Ranking the starts after fewer steps is not safe:
  // with a large region excluded the true plane can start out looking worse than a false one.)
  const Eigen::RowVector3d centre = samples.colwise().mean();
  const Eigen::MatrixX3d centred = samples.rowwise() - centre;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca(centred.transpose() * centred);
  std::vector<Eigen::Vector3d> directions = {pca.eigenvectors().col(0), pca.eigenvectors().col(1), pca.eigenvectors().col(2)};
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z) {
        const Eigen::Vector3d d(x, y, z);
        // One of each opposite pair: the first non-zero coordinate positive.
        if (d.isZero() || (x < 0) || (x == 0 && y < 0) || (x == 0 && y == 0 && z < 0)) continue;
        directions.push_back(d.normalized());
      }
  const Eigen::MatrixX3d coarse = everyNth(samples, 20);
  // Ranking the starts needs no fine targets: an eighth of them (about 3 mm apart) search faster.
  const Eigen::MatrixX3d coarseTargets = everyNth(targets, 8), coarseNormals = everyNth(targetNormals, 8);
  const detail::PointIndex coarseIndex(coarseTargets);
  SymmetryPlaneOptions brief = options;
  brief.maxIterations = 12;
  std::vector<std::future<SymmetryPlaneResult>> runs;
  for (const Eigen::Vector3d& normal : directions)
    runs.push_back(std::async(std::launch::async, [&, normal] {
      return runMirrorIcp(coarse, coarseIndex, coarseTargets, coarseNormals, Plane{centre.transpose(), normal}, brief);
    }));
  SymmetryPlaneResult best;
  best.rmsDistance = std::numeric_limits<double>::infinity();
  for (auto& run : runs) {
    const SymmetryPlaneResult result = run.get();
    if (result.rmsDistance < best.rmsDistance) best = result;
  }
  return refine(best.plane);
}

}  // namespace calvaria
