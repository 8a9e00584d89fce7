#include "calvaria/planning/compare/surface_distance.hpp"

#include <Eigen/Eigenvalues>
#include <optional>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/common/parallel_for.hpp"
#include "calvaria/planning/spatial/point_index.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"

namespace calvaria {
namespace {

// Barycentric coordinates of p (a point of triangle abc).
Eigen::Vector3d barycentric(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d v0 = b - a, v1 = c - a, v2 = p - a;
  const double d00 = v0.dot(v0), d01 = v0.dot(v1), d11 = v1.dot(v1), d20 = v2.dot(v0), d21 = v2.dot(v1);
  const double denominator = d00 * d11 - d01 * d01;
  if (denominator <= 0.0) return Eigen::Vector3d::Constant(1.0 / 3.0);
  const double v = (d11 * d20 - d01 * d21) / denominator, w = (d00 * d21 - d01 * d20) / denominator;
  return {1.0 - v - w, v, w};
}

// Unit normal of the plane through the points (the eigenvector of their scatter's smallest eigenvalue).
Eigen::Vector3d planeNormal(const Eigen::MatrixX3d& points, const std::vector<Eigen::Index>& rows) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (Eigen::Index r : rows) mean += points.row(r).transpose();
  mean /= double(rows.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (Eigen::Index r : rows) {
    const Eigen::Vector3d d = points.row(r).transpose() - mean;
    scatter += d * d.transpose();
  }
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(0);
}

}  // namespace

struct DistanceTarget::Impl {
  // A mesh: its triangles' index, face and vertex normals.
  std::optional<SurfaceIndex> surface;
  Eigen::MatrixX3d faceNormals, vertexNormals;
  // A cloud: its points' index and their estimated normals.
  std::optional<detail::PointIndex> cloud;
  Eigen::MatrixX3d points, pointNormals;
};

DistanceTarget::DistanceTarget(const TriMesh& shape) : impl_(std::make_unique<Impl>()) {
  if (shape.F.rows() > 0) {
    impl_->surface.emplace(shape);
    impl_->faceNormals = calvaria::faceNormals(shape);
    impl_->vertexNormals = calvaria::vertexNormals(shape);
    return;
  }
  if (shape.V.rows() < kCloudNormalNeighbours)
    throw Error("a point cloud to compare against needs at least " + std::to_string(kCloudNormalNeighbours) + " points, it has " +
                std::to_string(shape.V.rows()));
  impl_->points = shape.V;
  impl_->cloud.emplace(shape.V);
  impl_->pointNormals.resize(shape.V.rows(), 3);
  const Eigen::Vector3d centroid = shape.V.colwise().mean().transpose();
  detail::parallelFor(static_cast<std::size_t>(shape.V.rows()), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const auto row = static_cast<Eigen::Index>(i);
      const Eigen::Vector3d p = shape.V.row(row).transpose();
      Eigen::Vector3d n = planeNormal(shape.V, impl_->cloud->nearest(p, kCloudNormalNeighbours));
      if (n.dot(p - centroid) < 0.0) n = -n;
      impl_->pointNormals.row(row) = n.transpose();
    }
  });
}

DistanceTarget::~DistanceTarget() = default;
DistanceTarget::DistanceTarget(DistanceTarget&&) noexcept = default;
DistanceTarget& DistanceTarget::operator=(DistanceTarget&&) noexcept = default;

NearestOnSurface DistanceTarget::nearest(const Eigen::Vector3d& query) const {
  NearestOnSurface result;
  if (impl_->cloud) {
    const auto [index, squared] = impl_->cloud->closest(query);
    result.point = impl_->points.row(index).transpose();
    result.normal = impl_->pointNormals.row(index).transpose();
    result.distance = std::sqrt(squared);
  } else {
    const SurfacePoint closest = *impl_->surface->closestPoint(query);
    const TriMesh& mesh = impl_->surface->mesh();
    result.point = closest.point;
    result.distance = closest.distance;
    result.normal = impl_->faceNormals.row(closest.face).transpose();
    // On an edge or a corner the face found is one of several: the side is told by the normals
    // blended across them (the vertices'), which agree with every face there.
    const Eigen::Vector3i corners = mesh.F.row(closest.face).transpose();
    const Eigen::Vector3d weights = barycentric(closest.point, mesh.V.row(corners[0]).transpose(), mesh.V.row(corners[1]).transpose(),
                                                mesh.V.row(corners[2]).transpose());
    Eigen::Vector3d side = result.normal;
    if (weights.minCoeff() < 1e-9) {
      side = Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k) side += std::max(0.0, weights[k]) * impl_->vertexNormals.row(corners[k]).transpose();
    }
    const double along = (query - result.point).dot(side);
    result.signedDistance = along < 0.0 ? -result.distance : result.distance;
    return result;
  }
  result.signedDistance = (query - result.point).dot(result.normal) < 0.0 ? -result.distance : result.distance;
  return result;
}

}  // namespace calvaria
