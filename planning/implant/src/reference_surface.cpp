#include "calvaria/planning/implant/reference_surface.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/mesh/mesh_repair.hpp"
#include "calvaria/planning/mesh/primitive_meshes.hpp"
#include "calvaria/planning/mesh/surface_sampling.hpp"
#include "bone_tables.hpp"
#include "calvaria/planning/common/percentile.hpp"
#include "calvaria/planning/spatial/point_index.hpp"
#include "point_to_plane.hpp"

namespace calvaria {
namespace {

constexpr std::size_t kRingSamples = 6000;
constexpr double kReferenceReach = 20.0;  // mm of mirrored bone kept beyond the ring

// The faces whose centroid lies within `reach` of `centre`, in their order, with their vertices.
TriMesh facesNear(const TriMesh& mesh, const Eigen::Vector3d& centre, double reach) {
  std::vector<bool> near(static_cast<std::size_t>(mesh.F.rows()));
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) near[static_cast<std::size_t>(f)] = (faceCentroid(mesh, f) - centre).norm() <= reach;
  return keptFaces(mesh, near);
}

// Faces whose centroid lies outside the ring [inner, outer) around the centre are masked out.
std::vector<bool> outsideRing(const TriMesh& mesh, const Eigen::Vector3d& centre, double inner, double outer) {
  std::vector<bool> masked(static_cast<std::size_t>(mesh.F.rows()));
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const double d = (faceCentroid(mesh, f) - centre).norm();
    masked[static_cast<std::size_t>(f)] = d < inner || d >= outer;
  }
  return masked;
}

void requireSamples(const Eigen::MatrixX3d& samples, const DefectRegion& region, const char* what) {
  if (samples.rows() < 50)
    throw Error(fmt::format("{}: no bone on the ring {:.0f}-{:.0f} mm around ({:.1f}, {:.1f}, {:.1f}); is the defect centre "
                            "on the skull?",
                            what, region.radius, region.radius + region.ringWidth, region.centre.x(), region.centre.y(),
                            region.centre.z()));
}

}  // namespace

MirroredReference mirroredReference(const TriMesh& skull, const Plane& plane, const DefectRegion& region) {
  MirroredReference result;
  // Only the bone whose mirror image lands near the defect is copied (the fit moves it by a few mm
  // at most): the rest of the skull would only make the fit and every later ray slower.
  result.mesh = facesNear(skull, plane.reflect(region.centre), region.radius + region.ringWidth + kReferenceReach + 10.0);
  transformMesh(result.mesh, plane.reflectionLinear(), plane.reflectionTranslation());

  // Target: the skull's bone on the ring, with normals. Source: the mirrored copy on a slightly
  // narrower ring, so that every source point has bone to land on after a small motion.
  const double inner = region.radius, outer = region.radius + region.ringWidth;
  const TriMesh near = facesNear(skull, region.centre, outer + 2.0);
  std::vector<bool> targetMask = outsideRing(near, region.centre, inner - 2.0, outer + 2.0);
  std::vector<int> targetFaces;
  const Eigen::MatrixX3d targets = sampleSurface(near, 8 * kRingSamples, &targetMask, &targetFaces);
  requireSamples(targets, region, "mirrored template");
  const Eigen::MatrixX3d skullNormals = faceNormals(near);
  Eigen::MatrixX3d targetNormals(targets.rows(), 3);
  for (Eigen::Index i = 0; i < targets.rows(); ++i) targetNormals.row(i) = skullNormals.row(targetFaces[static_cast<std::size_t>(i)]);
  const detail::PointIndex index(targets);

  std::vector<bool> sourceMask = outsideRing(result.mesh, region.centre, inner, outer);
  Eigen::MatrixX3d source = sampleSurface(result.mesh, kRingSamples, &sourceMask);
  requireSamples(source, region, "mirrored template");

  // Coarse to fine: the fit settles on a quarter of the samples; a few steps on all of them polish it.
  const auto align = [&](Eigen::MatrixX3d& points, int maxIterations) {
    for (int iteration = 0; iteration < maxIterations; ++iteration) {
      ++result.iterations;
      // The worst 10 % are left out: bone that really is asymmetric, or the far edge of the ring.
      const detail::TrimmedStep icp = detail::trimmedPointToPlaneStep(points, index, targets, targetNormals, 0.9);
      result.rmsOnRing = icp.rms;
      const Eigen::Matrix3d& R = icp.rotation;
      const Eigen::Vector3d& t = icp.translation;
      points = ((points * R.transpose()).rowwise() + t.transpose()).eval();
      Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
      step.linear() = R;
      step.translation() = t;
      result.fit = step * result.fit;
      // Steps this small (0.02 mm) no longer change the implant; trimming can make the fit cycle there.
      if (Eigen::AngleAxisd(R).angle() < 1e-4 && t.norm() < 0.02) break;
    }
  };
  Eigen::MatrixX3d coarse(source.rows() / 4, 3);
  for (Eigen::Index i = 0; i < coarse.rows(); ++i) coarse.row(i) = source.row(4 * i);
  align(coarse, 60);
  source = ((source * result.fit.linear().transpose()).rowwise() + result.fit.translation().transpose()).eval();
  align(source, 5);
  transformMesh(result.mesh, result.fit.linear(), result.fit.translation());
  result.mesh = facesNear(result.mesh, region.centre, region.radius + region.ringWidth + kReferenceReach);
  return result;
}

SphereFit fitSphere(const Eigen::MatrixX3d& points) {
  if (points.rows() < 4) throw Error("sphere fit: needs at least 4 points");
  // Algebraic fit: |p|² = 2 c·p + (r² - |c|²) is linear in c and the constant.
  const Eigen::RowVector3d mean = points.colwise().mean();
  const Eigen::MatrixX3d P = points.rowwise() - mean;  // centred for conditioning
  Eigen::MatrixXd A(P.rows(), 4);
  Eigen::VectorXd b(P.rows());
  A.leftCols<3>() = 2.0 * P;
  A.col(3).setOnes();
  b = P.rowwise().squaredNorm();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  if (svd.singularValues()(3) < 1e-9 * svd.singularValues()(0))
    throw Error("sphere fit: the points lie on a plane or a line; no sphere is determined");
  const Eigen::Vector4d x = svd.solve(b);
  Eigen::Vector3d c = x.head<3>();
  double r = std::sqrt(std::max(0.0, x(3) + c.squaredNorm()));
  // Gauss-Newton on the geometric residuals |p - c| - r.
  for (int iteration = 0; iteration < 20; ++iteration) {
    Eigen::MatrixXd J(P.rows(), 4);
    Eigen::VectorXd residual(P.rows());
    for (Eigen::Index i = 0; i < P.rows(); ++i) {
      const Eigen::Vector3d d = P.row(i).transpose() - c;
      const double length = std::max(d.norm(), 1e-12);
      residual(i) = length - r;
      J.row(i) << -(d / length).transpose(), -1.0;
    }
    const Eigen::Vector4d delta = (J.transpose() * J).ldlt().solve(-J.transpose() * residual);
    c += delta.head<3>();
    r += delta(3);
    if (delta.norm() < 1e-10) break;
  }
  SphereFit fit;
  fit.centre = c + mean.transpose();
  fit.radius = r;
  fit.rmsResidual = std::sqrt(((P.rowwise() - c.transpose()).rowwise().norm().array() - r).square().mean());
  return fit;
}

SphereReference fitRingSphere(const SurfaceIndex& skullIndex, const DefectRegion& region) {
  const TriMesh& skull = skullIndex.mesh();
  std::vector<bool> mask = outsideRing(skull, region.centre, region.radius, region.radius + region.ringWidth);
  // Only the outer table: on the ring, faces whose normal points towards the skull's centre are the
  // inner table, and a sphere through both tables would lie inside the bone.
  const BoundingBox box = boundingBox(skull);
  const Eigen::Vector3d skullCentre = 0.5 * (box.min + box.max);
  for (Eigen::Index f = 0; f < skull.F.rows(); ++f) {
    if (mask[static_cast<std::size_t>(f)]) continue;
    const Eigen::Vector3d a = skull.V.row(skull.F(f, 0)), b = skull.V.row(skull.F(f, 1)), c = skull.V.row(skull.F(f, 2));
    if ((b - a).cross(c - a).dot(faceCentroid(skull, f) - skullCentre) <= 0.0) mask[static_cast<std::size_t>(f)] = true;
  }
  const Eigen::MatrixX3d samples = sampleSurface(skull, kRingSamples, &mask);
  requireSamples(samples, region, "sphere template");
  SphereReference result;
  result.sphere = fitSphere(samples);
  const SphereFit& sphere = result.sphere;

  // Bone thickness along the radius, from just outside the outer table down to the inner one.
  std::vector<double> thickness;
  for (Eigen::Index i = 0; i < samples.rows(); i += 10) {
    const Eigen::Vector3d p = samples.row(i).transpose();
    const Eigen::Vector3d outward = (p - sphere.centre).normalized();
    const auto hits = skullIndex.allHits(p + 3.0 * outward, -outward, 3.0 + 20.0);
    const detail::BoneTables tables = detail::boneTablesAlong(hits, outward, 0.0, 6.0, 15.0);
    if (tables.outer && tables.inner) thickness.push_back(tables.inner->distance - tables.outer->distance);
  }
  if (thickness.size() >= 10) result.boneThickness = detail::median(thickness);
  return result;
}

int sphereReferenceSegments(double radius) {
  // 2 mm between vertices at the equator: the facets stay within 0.01 mm of a sphere of a head's size,
  // and the index built over them (every design builds several) costs a quarter of 1 mm facets'.
  return std::max(64, static_cast<int>(std::ceil(2.0 * std::numbers::pi * radius / 2.0)));
}

SphereReference sphereReference(const SurfaceIndex& skullIndex, const DefectRegion& region) {
  SphereReference result = fitRingSphere(skullIndex, region);
  const SphereFit& sphere = result.sphere;
  const int segments = sphereReferenceSegments(sphere.radius);
  result.mesh = sphereMesh(sphere.centre, sphere.radius, segments / 2, segments);
  if (result.boneThickness > 0.0 && result.boneThickness < sphere.radius) {
    TriMesh inner = sphereMesh(sphere.centre, sphere.radius - result.boneThickness, segments / 2, segments);
    inner.F.col(1).swap(inner.F.col(2));  // faces into the head
    appendMesh(result.mesh, inner);
  }
  return result;
}

SphereReference sphereReference(const TriMesh& skull, const DefectRegion& region) {
  return sphereReference(SurfaceIndex(skull), region);
}

}  // namespace calvaria
