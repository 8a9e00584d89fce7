#include "calvaria/planning/implant/defect.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/mesh/mesh_boolean.hpp"
#include "calvaria/planning/mesh/primitive_meshes.hpp"

namespace calvaria {
namespace {

// The outward surface normal of the skull near `point`: the area-weighted normals of the vertices
// within `reach` that face the same way as the closest vertex. The inner table, a few mm below and
// facing the other way, is left out so it does not cancel the outer one.
Eigen::Vector3d surfaceNormalNear(const TriMesh& skull, const Eigen::Vector3d& point, double reach) {
  const Eigen::MatrixX3d normals = vertexNormals(skull);
  Eigen::Index closest = 0;
  (skull.V.rowwise() - point.transpose()).rowwise().squaredNorm().minCoeff(&closest);
  const Eigen::Vector3d reference = normals.row(closest);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (Eigen::Index v = 0; v < skull.V.rows(); ++v) {
    if ((skull.V.row(v).transpose() - point).squaredNorm() > reach * reach) continue;
    if (normals.row(v).dot(reference) > 0.0) sum += normals.row(v).transpose();
  }
  return sum.norm() > 0.0 ? Eigen::Vector3d(sum.normalized()) : reference;
}

}  // namespace

DefectResult makeDefect(const TriMesh& skull, const DefectSpec& spec) {
  if (!spec.centre.allFinite()) throw Error("defect: the centre must be three finite numbers");
  if (!(spec.radius > 0.0)) throw Error(fmt::format("defect: the radius must be positive, not {} mm", spec.radius));
  const int segments = std::max(48, static_cast<int>(std::ceil(2.0 * std::numbers::pi * spec.radius / spec.cutResolution)));

  DefectResult result;
  TriMesh tool;
  if (spec.shape == DefectShape::Sphere) {
    tool = sphereMesh(spec.centre, spec.radius, segments / 2, segments);
  } else {
    result.axis = surfaceNormalNear(skull, spec.centre, 0.5 * spec.radius);
    tool = cylinderMesh(spec.centre, result.axis, spec.radius, spec.cylinderHalfLength, segments);
  }
  result.piece = meshIntersection(skull, tool);
  result.removedVolume = signedVolume(result.piece);
  if (result.piece.F.rows() == 0 || result.removedVolume <= 0.0)
    throw Error(fmt::format("defect at ({:.1f}, {:.1f}, {:.1f}) with radius {} mm does not cut the skull: no bone to "
                            "remove (is the centre on the bone surface?)",
                            spec.centre.x(), spec.centre.y(), spec.centre.z(), spec.radius));
  result.defective = meshDifference(skull, tool);
  return result;
}

}  // namespace calvaria
